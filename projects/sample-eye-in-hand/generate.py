#!/usr/bin/env python3
"""Writes the sample pose files of projects/sample-eye-in-hand and projects/sample-eye-to-hand:
12 robot poses (base_from_gripper) and the camera's view of the chessboard (camera_from_target),
with realistic noise (robot 0.1 mm / 0.01 deg, camera pose 0.5 mm / 0.05 deg). Eye-in-hand: the
camera rides on the flange (known gripper_from_camera), the board is fixed. Eye-to-hand: the
camera is fixed in the cell (known base_from_camera), the board rides on the flange (known
gripper_from_target). Pure Python, fixed seed; the truth is in each folder's truth.json.
Run from projects/: python3 sample-eye-in-hand/generate.py"""
import json, math, random

random.seed(2026)

def qmul(a, b):
    w1, x1, y1, z1 = a; w2, x2, y2, z2 = b
    return (w1*w2 - x1*x2 - y1*y2 - z1*z2, w1*x2 + x1*w2 + y1*z2 - z1*y2,
            w1*y2 - x1*z2 + y1*w2 + z1*x2, w1*z2 + x1*y2 - y1*x2 + z1*w2)

def qconj(q): return (q[0], -q[1], -q[2], -q[3])

def qrot(q, v):
    r = qmul(qmul(q, (0.0, *v)), qconj(q)); return r[1:]

def qaxis(axis, angle):
    n = math.sqrt(sum(a*a for a in axis)); s = math.sin(angle/2)
    return (math.cos(angle/2), *(s*a/n for a in axis))

class T:
    def __init__(self, q, t): self.q, self.t = q, t
    def __mul__(self, o): return T(qmul(self.q, o.q), tuple(a+b for a, b in zip(qrot(self.q, o.t), self.t)))
    def inv(self):
        qi = qconj(self.q); return T(qi, tuple(-a for a in qrot(qi, self.t)))

def noisy(x, rot_deg, trans_m):
    axis = [random.gauss(0, 1) for _ in range(3)]
    q = qmul(qaxis(axis, math.radians(random.gauss(0, rot_deg))), x.q)
    return T(q, tuple(a + random.gauss(0, trans_m) for a in x.t))

def write(folder, rows_r, rows_c, truth):
    with open(folder + "/robot_poses.csv", "w") as f: f.write("id,tx,ty,tz,qx,qy,qz,qw\n" + "\n".join(rows_r) + "\n")
    with open(folder + "/camera_poses.csv", "w") as f: f.write("id,tx,ty,tz,qx,qy,qz,qw\n" + "\n".join(rows_c) + "\n")
    out = {}
    for name, x in truth.items():
        w, qx, qy, qz = x.q
        out[name] = {"translation_m": x.t, "quaternion_xyzw": [qx, qy, qz, w]}
    out["noise"] = {"robot": "0.1 mm, 0.01 deg (1 sigma)", "camera": "0.5 mm, 0.05 deg (1 sigma)"}
    with open(folder + "/truth.json", "w") as f: json.dump(out, f, indent=2)

def row(i, x):
    w, qx, qy, qz = x.q
    return "pose%02d,%.9f,%.9f,%.9f,%.12f,%.12f,%.12f,%.12f" % (i + 1, *x.t, qx, qy, qz, w)

def camera_view():
    # camera 0.35-0.55 m from the board, tilted 15-35 degrees about varied axes
    axis = (random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-0.3, 0.3))
    tilt = qaxis(axis, math.radians(random.uniform(15, 35)))
    spin = qaxis((0, 0, 1), math.radians(random.uniform(-60, 60)))
    return T(qmul(tilt, qmul(spin, qaxis((1, 0, 0), math.pi))),
             (random.uniform(-0.05, 0.05), random.uniform(-0.05, 0.05), random.uniform(0.35, 0.55)))

# Eye-in-hand.
gripper_from_camera = T(qaxis((0.1, -0.05, 1.0), math.radians(90.0)), (0.055, -0.032, 0.041))
base_from_target = T(qaxis((0.0, 0.0, 1.0), math.radians(180.0)), (0.55, 0.10, 0.02))
rows_r, rows_c = [], []
for i in range(12):
    camera_from_target = camera_view()
    base_from_gripper = base_from_target * camera_from_target.inv() * gripper_from_camera.inv()
    rows_r.append(row(i, noisy(base_from_gripper, 0.01, 0.0001)))
    rows_c.append(row(i, noisy(camera_from_target, 0.05, 0.0005)))
write("sample-eye-in-hand", rows_r, rows_c, {"gripper_from_camera": gripper_from_camera, "base_from_target": base_from_target})

# Eye-to-hand: base_from_gripper = base_from_camera * camera_from_target * target_from_gripper.
base_from_camera = T(qmul(qaxis((0, 0, 1), math.radians(-90.0)), qaxis((1, 0, 0), math.radians(-150.0))), (0.60, 0.55, 0.70))
gripper_from_target = T(qaxis((0.0, 1.0, 0.0), math.radians(180.0)), (0.0, 0.02, 0.085))
rows_r, rows_c = [], []
for i in range(12):
    camera_from_target = camera_view()
    base_from_gripper = base_from_camera * camera_from_target * gripper_from_target.inv()
    rows_r.append(row(i, noisy(base_from_gripper, 0.01, 0.0001)))
    rows_c.append(row(i, noisy(camera_from_target, 0.05, 0.0005)))
write("sample-eye-to-hand", rows_r, rows_c, {"base_from_camera": base_from_camera, "gripper_from_target": gripper_from_target})
