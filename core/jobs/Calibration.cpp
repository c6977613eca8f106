#include "jobs/Calibration.h"

#include "session/Assessment.h"
#include "session/ReprojectionRefinement.h"

namespace hew::jobs {

bool CalibrationOptions::check(std::string* why) const {
  if (!pipeline.check(why)) return false;
  if (settings && !settings->check(why)) return false;
  return true;
}

bool needsPreparation(const session::Session& s) {
  for (const auto& smp : s.samples) {
    if (smp.state == session::SampleState::Pending) return true;
    if (smp.state == session::SampleState::Detected && !smp.pose) return true;
  }
  return false;
}

Status prepareSession(session::Session& s, const std::string& sessionPath,
                      const session::PipelineOptions& o, session::PipelineReport& report,
                      ProgressSink& progress, const StopToken& stop) {
  bool needDetect = false, needPoses = false;
  for (const auto& x : s.samples) {
    needDetect = needDetect || (!x.image.empty() && x.state != session::SampleState::Excluded &&
                                (!x.detection || o.redetect));
  }
  if (needDetect) {
    if (!s.target)
      return Status::invalidInput(
          "the session has images to detect but no target: set the target "
          "(handeye-workbench detect SESSION --target ...) and run again");
    ScaledProgress detectProgress(progress, 0.0, 0.8);
    if (Status st = session::detectSession(s, sessionPath, o, report, detectProgress, stop); !st)
      return st;
    if (stop.stopRequested()) return Status::cancelled("cancelled");
  }
  for (const auto& x : s.samples)
    needPoses = needPoses || (x.state == session::SampleState::Detected && !x.pose);
  if (needPoses) {
    progress.report(0.8, "intrinsics");
    if (Status st = session::ensureIntrinsics(s, o, report); !st) return st;
  }
  // Every estimated pose again (given ones are kept): the pose method or the intrinsics may
  // have changed since they were estimated, and PnP per image costs little.
  progress.report(0.9, "target poses");
  if (Status st = session::estimatePoses(s, o, report); !st && needPoses) return st;
  session::countStates(s, report);
  progress.report(1.0, "prepared");
  return Status::ok();
}

namespace {

bool hasDetections(const session::Session& s) {
  for (const auto& x : s.samples)
    if (x.state == session::SampleState::Detected && x.detection && x.detection->found && x.pose)
      return true;
  return false;
}

}  // namespace

Expected<session::CalibrationResult> solveSession(const session::Session& s,
                                                  const session::CalibrationSettings& settings,
                                                  ProgressSink& progress, const StopToken& stop) {
  std::string why;
  if (!settings.check(&why)) return Status::invalidInput(why);
  const handeye::HandEyeOptions options = settings.handEyeOptions(s.setup);
  session::CalibrationResult out;
  out.invariantAngleToleranceDeg = options.invariantAngleToleranceDeg;
  out.invariantPitchToleranceM = options.invariantPitchToleranceM;
  out.minMotionAngleDeg = options.minMotionAngleDeg;
  out.minAxisSpreadDeg = options.minAxisSpreadDeg;
  const auto samples = session::poseSamples(s);
  const bool refine = settings.refine && s.target && s.camera && hasDetections(s);
  ScaledProgress solveProgress(progress, 0.0, refine ? 0.8 : 0.95);
  auto report = handeye::solveHandEye(samples, options, solveProgress, stop);
  if (!report) {
    if (report.status().code() == StatusCode::Cancelled) return report.status();
    if (report.status().code() == StatusCode::InvalidInput) return report.status();
    out.solveError = report.status().message();
    out.degenerate = report.status().code() == StatusCode::Degenerate;
  } else {
    out.report = std::move(*report);
  }
  if (out.report && out.report->selected >= 0 && refine) {
    progress.report(0.8, "image-space refinement");
    session::RefinementOptions ro;
    ro.refineIntrinsics = settings.refineIntrinsics;
    ro.stop = &stop;
    const auto& best = out.report->results[static_cast<size_t>(out.report->selected)];
    auto ref = session::refineReprojection(s, best.handEye, best.world, ro);
    if (stop.stopRequested()) return Status::cancelled("cancelled");
    if (ref)
      out.refinement = std::move(*ref);
    else
      out.refinementError = ref.status().message();
  }
  progress.report(0.97, "assessment");
  out.assessment = session::assessSamples(s, out.report ? &*out.report : nullptr, settings);
  session::decideVerdict(out, samples.size());
  progress.report(1.0, "done");
  return out;
}

Expected<CalibrationOutcome> runCalibration(session::Session& s, const std::string& sessionPath,
                                            const CalibrationOptions& options,
                                            ProgressSink& progress, const StopToken& stop) {
  std::string why;
  if (!options.check(&why)) return Status::invalidInput(why);
  CalibrationOutcome out;
  if (options.prepare) {
    ScaledProgress prepareProgress(progress, 0.0, 0.5);
    if (Status st =
            prepareSession(s, sessionPath, options.pipeline, out.pipeline, prepareProgress, stop);
        !st)
      return st;
  }
  out.usedSamples = session::poseSamples(s).size();
  ScaledProgress solveProgress(progress, options.prepare ? 0.5 : 0.0, 1.0);
  auto result =
      solveSession(s, options.settings ? *options.settings : s.settings, solveProgress, stop);
  if (!result) return result.status();
  out.result = std::move(*result);
  return out;
}

}  // namespace hew::jobs
