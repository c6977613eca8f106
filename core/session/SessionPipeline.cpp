#include "session/SessionPipeline.h"

#include "session/SampleTargetPose.h"
#include "session/SessionImport.h"
#include "targets/TargetDetector.h"

#include <map>

namespace hew::session {

bool PipelineOptions::check(std::string* why) const {
  if (!detect.check(why) || !intrinsics.check(why) || !pose.check(why)) return false;
  if (!isTargetPoseMethod(poseMethod)) {
    if (why)
      *why = "unknown pose method '" + poseMethod +
             "' (opencv, paraperspective, paraperspective-refined, nonlinear, weak-perspective)";
    return false;
  }
  if (!(maxReprojectionRmsPx > 0)) {
    if (why) *why = "maximum reprojection RMS must be > 0 px";
    return false;
  }
  return true;
}

void countStates(const Session& s, PipelineReport& r) {
  r.detected = s.count(SampleState::Detected);
  r.rejected = s.count(SampleState::Rejected);
  r.excluded = s.count(SampleState::Excluded);
  r.pending = s.count(SampleState::Pending);
}

Status detectSession(Session& s, const std::string& sessionPath, const PipelineOptions& o,
                     PipelineReport& report, ProgressSink& progress, const StopToken& stop) {
  std::string why;
  if (!o.check(&why)) return Status::invalidInput(why);
  if (!s.target)
    return Status::invalidInput("the session has no target description: import with --target ...");
  std::vector<size_t> which;
  std::vector<std::string> paths;
  for (size_t i = 0; i < s.samples.size(); ++i) {
    Sample& x = s.samples[i];
    if (x.state == SampleState::Excluded || x.image.empty()) continue;
    if (x.detection && !o.redetect) continue;
    auto path =
        containedImage(x.id, x.image, sessionPath, o.allowOutsideImages || imagesOutsideAllowed(s));
    if (!path) {
      x.detection.reset();
      if (x.pose && x.pose->source != "given") x.pose.reset();
      x.state = SampleState::Rejected;
      x.reason = path.status().message();
      report.messages.push_back(x.reason);
      continue;
    }
    which.push_back(i);
    paths.push_back(*path);
  }
  auto dets = targets::detectBatch(paths, *s.target, o.detect, progress, stop, o.threads);
  if (!dets) return dets.status();
  for (size_t k = 0; k < which.size(); ++k) {
    Sample& x = s.samples[which[k]];
    x.detection = (*dets)[k];
    if (x.pose && x.pose->source != "given") x.pose.reset();
    if (x.detection->found) {
      x.state = SampleState::Detected;
      x.reason.clear();
    } else {
      x.state = SampleState::Rejected;
      x.reason = x.detection->reason;
      report.messages.push_back("sample " + x.id + ": " + x.reason);
    }
  }
  countStates(s, report);
  return Status::ok();
}

Status ensureIntrinsics(Session& s, const PipelineOptions& o, PipelineReport& report) {
  if (s.camera) return Status::ok();
  std::vector<targets::TargetDetection> dets;
  for (const auto& x : s.samples)
    if (x.state == SampleState::Detected && x.detection) dets.push_back(*x.detection);
  const camera::ImageSizeVote size = camera::mostCommonImageSize(dets);
  auto r = camera::calibrateIntrinsics(dets, size.width, size.height, o.intrinsics);
  if (!r)
    return Status(r.status().code(),
                  "the session has no intrinsics and they cannot be calibrated from its images: " +
                      r.status().message() + " (give --intrinsics FILE)");
  s.camera = CameraInfo{r->intrinsics, "calibrated", r->rmsPx};
  report.intrinsicsCalibrated = true;
  report.intrinsicsRmsPx = r->rmsPx;
  for (size_t k = 0; k < r->views.size(); ++k)
    if (r->viewOutlier[k])
      report.messages.push_back("intrinsics: image of a sample reprojects at " +
                                std::to_string(r->viewRmsPx[k]) + " px (outlier)");
  return Status::ok();
}

Status estimatePoses(Session& s, const PipelineOptions& o, PipelineReport& report) {
  if (!s.camera) return Status::invalidInput("the session has no intrinsics");
  if (!isTargetPoseMethod(o.poseMethod))
    return Status::invalidInput("unknown pose method '" + o.poseMethod + "'");
  for (auto& x : s.samples) {
    if (x.state != SampleState::Detected) continue;
    if (x.pose && x.pose->source == "given") continue;
    if (!x.detection) {
      x.state = SampleState::Rejected;
      x.reason = "no detection and no given camera pose";
      continue;
    }
    auto sp0 = estimateSampleTargetPose(*x.detection, s.camera->intrinsics, o.pose, o.poseMethod);
    if (!sp0) {
      x.state = SampleState::Rejected;
      x.reason = "target pose: " + sp0.status().message();
      x.pose.reset();
      report.messages.push_back("sample " + x.id + ": " + x.reason);
      continue;
    }
    const camera::TargetPoseResult* p = &sp0->pose;
    if (!sp0->fallback.empty()) report.messages.push_back("sample " + x.id + ": " + sp0->fallback);
    SamplePose sp;
    sp.method = sp0->method;
    sp.fallback = sp0->fallback;
    sp.cameraFromTarget = p->cameraFromTarget;
    sp.source = "estimated";
    sp.reprojectionRmsPx = p->rmsPx;
    sp.ambiguous = p->ambiguous;
    sp.secondSolutionRmsPx = p->solutions.size() > 1 ? p->solutions[1].rmsPx : 0.0;
    sp.residualsPx = p->residualsPx;
    x.pose = sp;
    if (p->rmsPx > o.maxReprojectionRmsPx) {
      x.state = SampleState::Rejected;
      x.reason = "target pose reprojects at " + std::to_string(p->rmsPx) + " px (limit " +
                 std::to_string(o.maxReprojectionRmsPx) +
                 " px): wrong intrinsics or a bad detection";
      report.messages.push_back("sample " + x.id + ": " + x.reason);
    } else if (p->ambiguous) {
      report.messages.push_back(
          "sample " + x.id + ": the target pose is ambiguous (two solutions at " +
          std::to_string(p->solutions[0].rmsPx) + " and " + std::to_string(p->solutions[1].rmsPx) +
          " px): tilt the target more or move closer");
      if (o.rejectAmbiguous) {
        x.state = SampleState::Rejected;
        x.reason = "ambiguous target pose";
      }
    }
  }
  countStates(s, report);
  return Status::ok();
}

Status applyIntrinsics(Session& s, CameraInfo camera, const PipelineOptions& o,
                       PipelineReport& report) {
  std::string why;
  if (!camera.intrinsics.check(&why)) return Status::invalidInput("intrinsics: " + why);
  s.camera = std::move(camera);
  for (auto& x : s.samples) {
    if (x.pose && x.pose->source != "given") x.pose.reset();
    // Rejected by the pose step (wrong intrinsics, an ambiguous pose): judged again.
    const bool poseRejected =
        x.state == SampleState::Rejected && x.detection && x.detection->found &&
        (x.reason.rfind("target pose", 0) == 0 || x.reason == "ambiguous target pose");
    if (poseRejected) {
      x.state = SampleState::Detected;
      x.reason.clear();
    }
  }
  return estimatePoses(s, o, report);
}

std::vector<handeye::PoseSample> poseSamples(const Session& s) {
  std::vector<handeye::PoseSample> out;
  for (const auto& x : s.samples)
    if (x.state == SampleState::Detected && x.pose)
      out.push_back({x.id, x.baseFromGripper, x.pose->cameraFromTarget});
  return out;
}

}  // namespace hew::session
