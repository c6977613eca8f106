#!/usr/bin/env python3
"""Reference robot-side server for HandEye Workbench (issue 7), Python 3 standard library only.

The workbench connects over TCP and sends one JSON object per line; this server answers one
JSON object per line (README.md in this folder, and the README section "Robot pose server
protocol"):

    -> {"get":"pose","id":7}
    <- {"id":7,"base_from_gripper":[r11,r12,r13,tx, r21,r22,r23,ty, r31,r32,r33,tz, 0,0,0,1],
        "units":"m","stamp":1234.567,"status":"ok"}

    -> {"get":"status","id":8}
    <- {"id":8,"status":"ok"}

    anything else -> {"id":...,"error":"..."}

A cell integrator adapts ONE function: `read_controller_pose()` (or passes --pose / --poses
for a fixed or replayed pose). It must return the flange pose in the robot base frame as a
4x4 row-major matrix in metres (base_from_gripper), or raise RobotUnavailable with a reason.
The workbench never commands the robot to move: this server only reports.

Options for tests and demos: --send ur|kuka|matrix picks the reply convention ("pose" numbers
with their convention flags instead of the 4x4), --drop-after N closes each connection after
N replies, --malformed K replaces the K-th reply of each connection by a line that is not
JSON, --no-id leaves the request id out of the replies, --allow-set accepts
{"set":"pose","base_from_gripper":[16]} so that a test can move the "robot".
"""

import argparse
import json
import math
import socket
import socketserver
import sys
import threading
import time


class RobotUnavailable(Exception):
    """The controller cannot give a pose now (not homed, E-stop, link down): the reason goes to the workbench."""


# ----------------------------------------------------------------------------------------
# Adapt here: read the current flange pose from your controller.
# ----------------------------------------------------------------------------------------
_state_lock = threading.Lock()
_state = {"pose": [1.0, 0.0, 0.0, 0.4, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.5, 0.0, 0.0, 0.0, 1.0],
          "replay": None, "replay_index": 0, "status": "ok"}


def read_controller_pose():
    """Returns (base_from_gripper as 16 floats row-major in metres, status string).

    Replace the body with your controller's API, for example:
      UR (RTDE):     x y z rx ry rz = rtde_r.getActualTCPPose()  -> matrix_from_rotvec(...)
      KUKA (RSI/EKI): $POS_ACT X Y Z A B C (mm, deg)              -> matrix_from_kuka(...)
      Franka:        O_T_EE (column-major 16)                      -> transpose it
    Raise RobotUnavailable("reason") when there is no valid pose.
    """
    with _state_lock:
        if _state["replay"]:
            pose = _state["replay"][_state["replay_index"] % len(_state["replay"])]
            _state["replay_index"] += 1
            return list(pose), _state["status"]
        return list(_state["pose"]), _state["status"]


# ----------------------------------------------------------------------------------------
# Conventions (what --send picks; the workbench reads each through session/RobotPoseFormat).
# ----------------------------------------------------------------------------------------
def rotvec_from_matrix(m):
    r = [[m[0], m[1], m[2]], [m[4], m[5], m[6]], [m[8], m[9], m[10]]]
    c = max(-1.0, min(1.0, (r[0][0] + r[1][1] + r[2][2] - 1.0) / 2.0))
    angle = math.acos(c)
    if angle < 1e-12:
        return [0.0, 0.0, 0.0]
    if math.pi - angle < 1e-6:
        # Near pi: the axis from the diagonal.
        axis = [math.sqrt(max(0.0, (r[i][i] + 1.0) / 2.0)) for i in range(3)]
        k = max(range(3), key=lambda i: axis[i])
        for j in range(3):
            if j != k:
                axis[j] = math.copysign(axis[j], r[k][j] + r[j][k])
        return [angle * a for a in axis]
    s = 2.0 * math.sin(angle)
    axis = [(r[2][1] - r[1][2]) / s, (r[0][2] - r[2][0]) / s, (r[1][0] - r[0][1]) / s]
    return [angle * a for a in axis]


def kuka_abc_from_matrix(m):
    """R = Rz(A) Ry(B) Rx(C), degrees (KUKA A B C)."""
    r20 = max(-1.0, min(1.0, m[8]))
    b = math.asin(-r20)
    if abs(math.cos(b)) > 1e-9:
        a = math.atan2(m[4], m[0])
        c = math.atan2(m[9], m[10])
    else:
        a = math.atan2(-m[1], m[5])
        c = 0.0
    return [math.degrees(a), math.degrees(b), math.degrees(c)]


def build_reply(pose, status, send):
    reply = {"stamp": time.monotonic(), "status": status}
    if send == "matrix":
        reply["base_from_gripper"] = pose
        reply["units"] = "m"
    elif send == "ur":
        reply["pose"] = [pose[3], pose[7], pose[11]] + rotvec_from_matrix(pose)
        reply["units"] = "m"
        reply["rotation"] = "rotvec"
    elif send == "kuka":
        reply["pose"] = [1000.0 * pose[3], 1000.0 * pose[7], 1000.0 * pose[11]] + kuka_abc_from_matrix(pose)
        reply["preset"] = "kuka"
    elif send == "mm-matrix":
        reply["base_from_gripper"] = [v * 1000.0 if i in (3, 7, 11) else v for i, v in enumerate(pose)]
        reply["units"] = "mm"
    return reply


def valid_matrix(values):
    return isinstance(values, list) and len(values) == 16 and all(isinstance(v, (int, float)) for v in values)


# ----------------------------------------------------------------------------------------
# The line protocol.
# ----------------------------------------------------------------------------------------
class Handler(socketserver.StreamRequestHandler):
    def handle(self):
        opts = self.server.options
        replies = 0
        try:
            while True:
                # A line longer than MAX_LINE is refused and the connection closed (an
                # unbounded readline let one client grow the server by 100 MB, review D14).
                raw = self.rfile.readline(MAX_LINE + 1)
                if not raw:
                    return
                if len(raw) > MAX_LINE and not raw.endswith(b"\n"):
                    self.send({"error": "request longer than %d bytes" % MAX_LINE})
                    return
                line = raw.decode("utf-8", "replace").strip()
                if not line:
                    continue
                try:
                    request = json.loads(line)
                except ValueError:
                    self.send({"error": "request is not JSON: " + line[:60]})
                    continue
                if not isinstance(request, dict):
                    self.send({"error": "request must be a JSON object"})
                    continue
                rid = request.get("id")
                reply = self.answer(request, opts)
                if rid is not None and not opts.no_id:
                    reply["id"] = rid
                replies += 1
                if opts.malformed and replies == opts.malformed:
                    self.wfile.write(b"this is not JSON {\n")
                    self.wfile.flush()
                    continue
                self.send(reply)
                if opts.drop_after and replies >= opts.drop_after:
                    return  # closes the connection (the server keeps listening)
        except (ConnectionResetError, BrokenPipeError, socket.timeout):
            return

    def answer(self, request, opts):
        if request.get("get") == "pose":
            try:
                pose, status = read_controller_pose()
            except RobotUnavailable as e:
                return {"error": str(e)}
            return build_reply(pose, status, opts.send)
        if request.get("get") == "status":
            with _state_lock:
                return {"status": _state["status"]}
        if request.get("set") == "pose" and opts.allow_set:
            values = request.get("base_from_gripper")
            if not valid_matrix(values):
                return {"error": "set pose needs base_from_gripper: 16 numbers"}
            with _state_lock:
                _state["pose"] = [float(v) for v in values]
                _state["replay"] = None
            return {"status": "ok"}
        if request.get("set") == "status" and opts.allow_set:
            with _state_lock:
                _state["status"] = str(request.get("status", "ok"))
            return {"status": "ok"}
        return {"error": "unknown request: " + json.dumps(request)[:80] + " (expected {\"get\":\"pose\"})"}

    def send(self, obj):
        self.wfile.write((json.dumps(obj) + "\n").encode("utf-8"))
        self.wfile.flush()


MAX_LINE = 64 * 1024       # bytes per request line (the workbench's own limit for replies)
MAX_CONNECTIONS = 16       # open connections (one thread each); more are refused at once
IDLE_TIMEOUT_S = 300.0     # a connection silent for this long is closed


class Server(socketserver.ThreadingTCPServer):
    allow_reuse_address = True
    daemon_threads = True

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self._slots = threading.BoundedSemaphore(MAX_CONNECTIONS)

    def process_request(self, request, client_address):
        # Bounded threads (review D14: 300 idle connections made 301 threads).
        if not self._slots.acquire(blocking=False):
            try:
                request.sendall(b'{"error":"too many connections"}\n')
            except OSError:
                pass
            self.shutdown_request(request)
            return
        request.settimeout(IDLE_TIMEOUT_S)
        super().process_request(request, client_address)

    def process_request_thread(self, request, client_address):
        try:
            super().process_request_thread(request, client_address)
        finally:
            self._slots.release()


def main(argv=None):
    p = argparse.ArgumentParser(description="HandEye Workbench reference robot pose server (JSON lines over TCP)")
    p.add_argument("--host", default="127.0.0.1", help="address to listen on (default loopback; 0.0.0.0 exposes the unauthenticated server to every interface)")
    p.add_argument("--port", type=int, default=30555, help="TCP port (0: a free one, printed on stdout)")
    p.add_argument("--pose", help="a fixed base_from_gripper: 16 numbers, row-major, metres")
    p.add_argument("--poses", help="a file with one 16-number row-major pose per line, replayed one per request")
    p.add_argument("--send", choices=["matrix", "ur", "kuka", "mm-matrix"], default="matrix",
                   help="reply convention: 4x4 base_from_gripper in m (default), UR x y z rx ry rz, KUKA X Y Z A B C, 4x4 in mm")
    p.add_argument("--drop-after", type=int, default=0, help="close each connection after N replies (tests)")
    p.add_argument("--malformed", type=int, default=0, help="send a non-JSON line instead of the K-th reply of each connection (tests)")
    p.add_argument("--no-id", action="store_true", help="do not echo request ids")
    p.add_argument("--allow-set", action="store_true", help="accept {\"set\":\"pose\",...} and {\"set\":\"status\",...} (tests, demos)")
    opts = p.parse_args(argv)
    if opts.pose:
        values = [float(v) for v in opts.pose.replace(",", " ").split()]
        if len(values) != 16:
            p.error("--pose needs 16 numbers")
        _state["pose"] = values
    if opts.poses:
        rows = []
        with open(opts.poses) as f:
            for line in f:
                values = [float(v) for v in line.replace(",", " ").split()] if line.strip() and not line.startswith("#") else []
                if values:
                    if len(values) != 16:
                        p.error("--poses: every line needs 16 numbers")
                    rows.append(values)
        _state["replay"] = rows
    server = Server((opts.host, opts.port), Handler)
    server.options = opts
    host, port = server.server_address[:2]
    print("hew_robot_server listening on %s:%d" % (host, port), flush=True)
    try:
        server.serve_forever(poll_interval=0.1)
    except KeyboardInterrupt:
        pass
    finally:
        server.server_close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
