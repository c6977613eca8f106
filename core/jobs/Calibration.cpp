#include "jobs/Calibration.h"

#include "handeye/Outliers.h"
#include "session/Assessment.h"
#include "session/CameraPoseNoise.h"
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

namespace {

// The hand-eye options of a session: its settings, and each image's camera-pose noise from its
// corners when every used sample has them (the robot's levels are then what is estimated).
handeye::HandEyeOptions sessionOptions(const session::Session& s,
                                       const session::CalibrationSettings& settings) {
  handeye::HandEyeOptions o = settings.handEyeOptions(s.setup);
  if (auto noise = session::cameraPoseNoise(s)) {
    o.noise.cameraAtOnePx = std::move(noise->covarianceAtOnePx);
    o.noise.cornerSigmaPx = noise->cornerSigmaPx;
    o.noiseEstimation = handeye::NoiseEstimation::RobotOnly;
  }
  return o;
}

// Drops the outliers from the samples (and their camera covariances).
void keepInliers(const handeye::OutlierScreening& sc, std::vector<handeye::PoseSample>& samples,
                 handeye::HandEyeOptions& o) {
  std::vector<handeye::PoseSample> kept;
  std::vector<handeye::Matrix6d> covariances;
  size_t next = 0;
  for (size_t i = 0; i < samples.size(); ++i) {
    if (next < sc.outliers.size() && sc.outliers[next] == i) {
      ++next;
      continue;
    }
    kept.push_back(samples[i]);
    if (!o.noise.cameraAtOnePx.empty()) covariances.push_back(o.noise.cameraAtOnePx[i]);
  }
  samples = std::move(kept);
  if (!o.noise.cameraAtOnePx.empty()) o.noise.cameraAtOnePx = std::move(covariances);
}

// Screens the used samples for outliers (settings.rejectOutliers); the kept ones stay in
// `samples`. A screening that cannot fit leaves every sample in (the solve then says why).
Status screen(const session::Session& s, const session::CalibrationSettings& settings,
              std::vector<handeye::PoseSample>& samples, handeye::HandEyeOptions& o,
              session::CalibrationResult& out, const StopToken& stop) {
  handeye::OutlierOptions oo;
  for (const auto& x : s.samples)
    if (x.keep) oo.keep.push_back(x.id);
  if (!settings.rejectOutliers || samples.size() <= oo.minSamples) return Status::ok();
  auto sc = handeye::screenOutliers(samples, o, oo, stop);
  if (!sc) {
    if (sc.status().code() == StatusCode::Cancelled) return sc.status();
    return Status::ok();
  }
  out.sampleTests = sc->tests;
  out.testThresholdMahalanobis2 = sc->threshold;
  for (size_t i : sc->outliers) out.outliers.push_back({samples[i].id, sc->tests[i].reason});
  keepInliers(*sc, samples, o);
  return Status::ok();
}

}  // namespace

Expected<session::CalibrationResult> solveSession(const session::Session& s,
                                                  const session::CalibrationSettings& settings,
                                                  ProgressSink& progress, const StopToken& stop) {
  std::string why;
  if (!settings.check(&why)) return Status::invalidInput(why);
  handeye::HandEyeOptions options = sessionOptions(s, settings);
  session::CalibrationResult out;
  out.invariantAngleToleranceDeg = options.invariantAngleToleranceDeg;
  out.invariantPitchToleranceM = options.invariantPitchToleranceM;
  out.minMotionAngleDeg = options.minMotionAngleDeg;
  out.minAxisSpreadDeg = options.minAxisSpreadDeg;
  auto samples = session::poseSamples(s);
  const size_t used = samples.size();
  const bool refine = settings.refine && s.target && s.camera && hasDetections(s);
  progress.report(0.0, "convention check");
  out.conventions = session::checkConventions(samples, options.setup, {}, &stop);
  progress.report(0.05, "outlier screening");
  if (Status st = screen(s, settings, samples, options, out, stop); !st) return st;
  if (stop.stopRequested()) return Status::cancelled("cancelled");
  ScaledProgress solveProgress(progress, 0.1, refine ? 0.8 : 0.95);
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
    ro.robotNoise = out.report->noise;
    for (const auto& o : out.outliers) ro.excluded.push_back(o.id);
    const auto& best = out.report->results[static_cast<size_t>(out.report->selected)];
    auto ref = session::refineReprojection(s, best.handEye, best.world, ro);
    if (stop.stopRequested()) return Status::cancelled("cancelled");
    if (ref)
      out.refinement = std::move(*ref);
    else
      out.refinementError = ref.status().message();
  }
  progress.report(0.97, "assessment");
  out.assessment = session::assessSamples(s, &out, settings);
  session::decideVerdict(out, used - out.outliers.size());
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
