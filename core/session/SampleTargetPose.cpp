#include "session/SampleTargetPose.h"

#include "pose/PoseSolver.h"

#include <algorithm>
#include <cmath>

namespace hew::session {

bool isTargetPoseMethod(const std::string& name) {
  return name == "opencv" || pose::poseMethodFromName(name).has_value();
}

namespace {

// The thesis method on ideal (undistorted, skew-free) pixels u = fx x + cx, v = fy y + cy:
// every distortion model of CameraIntrinsics is removed by its own undistortion, and the
// pose of the normalised points is unchanged (eq. 4.3–4.4).
Expected<camera::TargetPoseResult> thesisPose(const targets::TargetDetection& d,
                                              const camera::CameraIntrinsics& k,
                                              const camera::TargetPoseOptions& o,
                                              pose::PoseMethod m, const pose::PoseOptions& po) {
  std::vector<cv::Point2d> px;
  px.reserve(d.size());
  for (const auto& p : d.imagePoints) px.emplace_back(p.x(), p.y());
  const auto xy = k.normalise(px);
  std::vector<Eigen::Vector2d> ideal;
  ideal.reserve(xy.size());
  for (const auto& q : xy) ideal.emplace_back(k.fx * q.x + k.cx, k.fy * q.y + k.cy);
  pose::PinholeIntrinsics pk;
  pk.fx = k.fx;
  pk.fy = k.fy;
  pk.cx = k.cx;
  pk.cy = k.cy;
  auto r = pose::estimatePose(m, d.objectPoints, ideal, pk, po);
  if (!r) return r.status();
  if (!r->converged)
    return Status::degenerate(std::string(pose::poseMethodName(m)) + " did not converge");
  camera::TargetPoseResult out;
  std::vector<geometry::Rigid3> poses;
  if (r->solutions.empty()) poses.push_back(r->cameraFromObject);
  for (const auto& s : r->solutions) poses.push_back(s.cameraFromObject);
  // Errors on the detected (distorted) pixels, as OpenCV's path reports them.
  for (const auto& p : poses)
    out.solutions.push_back({p, camera::rmsOf(camera::reprojectionResiduals(d, k, p))});
  std::stable_sort(out.solutions.begin(), out.solutions.end(),
                   [](const camera::PoseSolution& a, const camera::PoseSolution& b) {
                     return a.rmsPx < b.rmsPx;
                   });
  out.cameraFromTarget = out.solutions[0].cameraFromTarget;
  out.rmsPx = out.solutions[0].rmsPx;
  out.residualsPx = camera::reprojectionResiduals(d, k, out.cameraFromTarget);
  // The same ambiguity rule as the OpenCV path, on the two coplanar solutions (fig. 4.8).
  out.ambiguous =
      out.solutions.size() > 1 &&
      out.solutions[1].rmsPx < o.ambiguityRatio * out.solutions[0].rmsPx + o.ambiguityMarginPx;
  if (!std::isfinite(out.rmsPx)) return Status::degenerate("non-finite reprojection error");
  return out;
}

}  // namespace

Expected<SampleTargetPose> estimateSampleTargetPose(const targets::TargetDetection& detection,
                                                    const camera::CameraIntrinsics& intrinsics,
                                                    const camera::TargetPoseOptions& options,
                                                    const std::string& method,
                                                    const pose::PoseOptions& thesisOptions) {
  SampleTargetPose out;
  if (method != "opencv") {
    const auto m = pose::poseMethodFromName(method);
    if (!m) return Status::invalidInput("unknown pose method '" + method + "'");
    auto r = thesisPose(detection, intrinsics, options, *m, thesisOptions);
    if (r) {
      out.pose = std::move(*r);
      out.method = method;
      return out;
    }
    out.fallback = method + " failed (" + r.status().message() + "): OpenCV solvePnP used";
  }
  auto r = camera::estimateTargetPose(detection, intrinsics, options);
  if (!r) return r.status();
  out.pose = std::move(*r);
  out.method = "opencv";
  return out;
}

}  // namespace hew::session
