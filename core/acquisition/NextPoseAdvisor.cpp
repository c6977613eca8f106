#include "acquisition/NextPoseAdvisor.h"

#include "geometry/Rotation.h"
#include "geometry/Units.h"

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace hew::acquisition {

namespace {
using geometry::kDegPerRad;

Eigen::Vector3d singularValuesOf(const std::vector<Eigen::Vector3d>& axes) {
  if (axes.empty()) return Eigen::Vector3d::Zero();
  Eigen::MatrixXd m(static_cast<Eigen::Index>(axes.size()), 3);
  for (size_t i = 0; i < axes.size(); ++i)
    m.row(static_cast<Eigen::Index>(i)) = axes[i].transpose();
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(m);
  // Fewer than 3 axes give fewer singular values: the missing ones are 0 (an n × 3 matrix
  // of rank n < 3), not whatever a fixed-size copy would read past the end.
  const Eigen::VectorXd sv = svd.singularValues();
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  for (Eigen::Index i = 0; i < std::min<Eigen::Index>(3, sv.size()); ++i)
    out[i] = sv[i] / std::sqrt(static_cast<double>(axes.size()));
  return out;
}

std::string vec(const Eigen::Vector3d& v, int precision) {
  char b[96];
  std::snprintf(b, sizeof b, "(%.*f, %.*f, %.*f)", precision, v.x(), precision, v.y(), precision,
                v.z());
  return b;
}
}  // namespace

CoverageReport adviseNextPose(const AdvisorInput& in) {
  CoverageReport out;
  const auto& k = in.camera;
  // Board size and centre in the target frame.
  double w = 0, h = 0;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  const std::vector<Eigen::Vector3d>& pts = in.boardPoints;
  if (!pts.empty()) {
    Eigen::Vector3d lo = pts[0], hi = pts[0];
    for (const auto& p : pts) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    centre = 0.5 * (lo + hi);
    w = hi.x() - lo.x();
    h = hi.y() - lo.y();
  }
  // Usable distances: the board spans at most 90 % and at least 25 % of the image width.
  const double boardSize = std::max(w, h);
  out.minDistanceM = k.fx * boardSize / (0.90 * k.width);
  out.maxDistanceM = k.fx * boardSize / (0.25 * k.width);

  for (size_t i = 1; i < in.samples.size(); ++i) {
    const geometry::Rigid3 a =
        in.samples[i].cameraFromTarget * in.samples[i - 1].cameraFromTarget.inverse();
    const auto aa = geometry::axisAngleFromRotation(a.rotation());
    if (aa.angle * kDegPerRad < 0.5) continue;  // no axis to speak of
    out.axes.push_back(aa.axis);
    out.anglesDeg.push_back(aa.angle * kDegPerRad);
  }
  out.singularValues = singularValuesOf(out.axes);

  PoseSuggestion& best = out.next;
  if (in.samples.empty()) {
    best.message = "Take a first sample: the whole board in view, roughly facing the camera.";
    return out;
  }
  const auto& last = in.samples.back();
  double bestScore = -1;
  size_t bestBase = in.samples.size() - 1;
  // Orbit from the last sample's view (the robot is there), or from any of the last 8
  // (the robot can go back there first).
  const size_t firstBase = in.limits.orbitFromAnySample && in.samples.size() > 8
                               ? in.samples.size() - 8
                           : in.limits.orbitFromAnySample ? 0
                                                          : in.samples.size() - 1;
  for (size_t b = firstBase; b < in.samples.size(); ++b) {
    const auto& base = in.samples[b];
    const Eigen::Vector3d centreInCamera = base.cameraFromTarget * centre;
    // Candidate axes: a Fibonacci sphere (half of it: an axis and its opposite are the same
    // line; the sign of the angle covers both), angles from the largest allowed down.
    const int candidates = 160;
    const double golden = M_PI * (3.0 - std::sqrt(5.0));
    for (int c = 0; c < candidates; ++c) {
      const double z = 1.0 - (c + 0.5) / candidates;  // z in (0, 1]
      const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
      const Eigen::Vector3d axis(r * std::cos(golden * c), r * std::sin(golden * c), z);
      for (double fraction : {1.0, 0.75, 0.5, 0.35}) {
        for (double sign : {1.0, -1.0}) {
          const double angle = sign * fraction * in.limits.maxMoveDeg / kDegPerRad;
          // Orbit about the line through the board centre: camLastFromCamNew = D.
          const Eigen::Matrix3d rot = geometry::rotationFromAxisAngle(axis, angle);
          const geometry::Rigid3 d(rot, centreInCamera - rot * centreInCamera);
          const geometry::Rigid3 camNewFromTarget = d.inverse() * base.cameraFromTarget;
          // Constraints: board in the image with a margin, tilt, distance.
          bool ok = true;
          std::vector<Eigen::Vector3d> inCamera;
          inCamera.reserve(pts.size());
          for (const auto& p : pts) {
            inCamera.push_back(camNewFromTarget * p);
            if (inCamera.back().z() <= 1e-3) {
              ok = false;
              break;
            }
          }
          if (!ok) continue;
          const double mu = in.limits.imageMarginFraction * k.width,
                       mv = in.limits.imageMarginFraction * k.height;
          for (const auto& q : k.project(inCamera))
            if (q.x < mu || q.x > k.width - mu || q.y < mv || q.y > k.height - mv) {
              ok = false;
              break;
            }
          if (!ok) continue;
          const Eigen::Vector3d normal = camNewFromTarget.rotation().col(2);
          const double tilt = std::acos(std::min(1.0, std::abs(normal.z()))) * kDegPerRad;
          const double distance = (camNewFromTarget * centre).norm();
          if (tilt > in.limits.maxTiltDeg || tilt < in.limits.minTiltDeg ||
              distance < out.minDistanceM || distance > out.maxDistanceM)
            continue;
          std::optional<geometry::Rigid3> baseFromGripperNew;
          if (in.gripperFromCamera) {
            // B_new = B_base X⁻¹ D X  with X⁻¹ = gripperFromCamera.
            baseFromGripperNew =
                base.baseFromGripper * *in.gripperFromCamera * d * in.gripperFromCamera->inverse();
            const Eigen::Vector3d p = baseFromGripperNew->translation();
            const double radius = std::hypot(p.x(), p.y());
            if (radius < in.limits.minRadiusM || radius > in.limits.maxRadiusM ||
                p.z() < in.limits.minHeightM || p.z() > in.limits.maxHeightM)
              continue;
          }
          // Views too close to one already taken add little.
          if (in.limits.minViewSeparationDeg > 0) {
            bool near = false;
            for (const auto& x : in.samples)
              near = near || geometry::angleBetween(x.cameraFromTarget.rotation(),
                                                    camNewFromTarget.rotation()) *
                                     kDegPerRad <
                                 in.limits.minViewSeparationDeg;
            if (near) continue;
          }
          // The new motion's axis (from the last sample's view; for an orbit from the last
          // sample it is the orbit's axis).
          Eigen::Vector3d motionAxis = axis;
          if (b + 1 != in.samples.size()) {
            const auto aa = geometry::axisAngleFromRotation(
                (camNewFromTarget * last.cameraFromTarget.inverse()).rotation());
            if (aa.angle * kDegPerRad < 0.5) continue;
            motionAxis = aa.axis;
          }
          std::vector<Eigen::Vector3d> axes = out.axes;
          axes.push_back(motionAxis);
          const Eigen::Vector3d sv = singularValuesOf(axes);
          const double sigmaMin = sv.minCoeff();
          // Prefer the larger σ_min, then (while fewer than 3 axes make σ_min 0) the larger
          // second singular value, i.e. an axis far from the first, then the larger angle
          // (better conditioned translation, eq. 2.6.2).
          const double score = sigmaMin + 1e-2 * sv[1] + 1e-3 * std::abs(angle);
          if (score > bestScore) {
            bestScore = score;
            best.found = true;
            best.axisInCamera = axis;
            best.angleDeg = angle * kDegPerRad;
            best.predictedSigmaMin = sigmaMin;
            best.tiltDeg = tilt;
            best.distanceM = distance;
            best.baseFromGripper = baseFromGripperNew;
            best.baseSampleId = base.id;
            bestBase = b;
          }
        }
      }
    }
  }  // bases
  (void)bestBase;
  if (!best.found) {
    best.message =
        "No move within the limits keeps the whole board in view: widen the tilt or reach limits, "
        "or move the board.";
    return out;
  }
  const double oldMin = out.singularValues.minCoeff();
  const size_t n = out.axes.size();
  if (in.currentRotationSigmaDeg > 0 && best.predictedSigmaMin > 1e-9 && n > 0 && oldMin > 1e-9)
    best.predictedRotationSigmaDeg =
        in.currentRotationSigmaDeg * (oldMin * std::sqrt(static_cast<double>(n))) /
        (best.predictedSigmaMin * std::sqrt(static_cast<double>(n + 1)));
  char b[512];
  std::snprintf(
      b, sizeof b,
      "Next pose: orbit the camera by %.0f deg about axis %s (camera frame of sample %s) through "
      "the board "
      "centre; tilt %.0f deg, distance %.2f m. Axis coverage (smallest singular value of the "
      "stacked motion axes, which a new motion never lowers) %.3f -> %.3f.",
      best.angleDeg, vec(best.axisInCamera, 2).c_str(), best.baseSampleId.c_str(), best.tiltDeg,
      best.distanceM, oldMin * std::sqrt(static_cast<double>(n)),
      best.predictedSigmaMin * std::sqrt(static_cast<double>(n + 1)));
  best.message = b;
  if (best.baseFromGripper) {
    const auto rpy = geometry::rollPitchYawFromRotation(best.baseFromGripper->rotation());
    std::snprintf(
        b, sizeof b,
        " Robot target base_from_gripper: position %s m, roll/pitch/yaw (%.1f, %.1f, %.1f) deg.",
        vec(best.baseFromGripper->translation(), 3).c_str(), rpy.roll * kDegPerRad,
        rpy.pitch * kDegPerRad, rpy.yaw * kDegPerRad);
    best.message += b;
  } else {
    best.message +=
        " (Solve once to get the robot pose for this move and check it against the reach limits.)";
  }
  if (best.predictedRotationSigmaDeg > 0) {
    std::snprintf(b, sizeof b, " Predicted 1-sigma of the rotation of X: %.4f -> %.4f deg.",
                  in.currentRotationSigmaDeg, best.predictedRotationSigmaDeg);
    best.message += b;
  }
  return out;
}

}  // namespace hew::acquisition
