#include "widgets/SnapshotFactory.h"

#include "geometry/Units.h"
#include "session/Assessment.h"
#include "session/SessionPipeline.h"
#include "targets/TargetLayout.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

namespace hew::widgets {

namespace {

using geometry::kDegPerRad;

std::vector<Eigen::Vector2d> project(const camera::CameraIntrinsics& k,
                                     const Rigid3& cameraFromTarget,
                                     const std::vector<Eigen::Vector3d>& pointsInTarget) {
  std::vector<Eigen::Vector3d> inCamera;
  inCamera.reserve(pointsInTarget.size());
  for (const auto& p : pointsInTarget) {
    const Eigen::Vector3d q = cameraFromTarget * p;
    if (q.z() > 1e-6) inCamera.push_back(q);
  }
  std::vector<Eigen::Vector2d> out;
  if (inCamera.empty()) return out;
  for (const auto& p : k.project(inCamera)) out.emplace_back(p.x, p.y);
  return out;
}

TargetLayoutView targetView(const session::Session& s) {
  targets::TargetSpec spec;  // the default 9×6 / 25 mm chessboard when the session has none
  if (s.target) spec = *s.target;
  TargetLayoutView v;
  v.type = targets::targetTypeName(spec.type);
  v.cols = spec.cols;
  v.rows = spec.rows;
  v.squareM = spec.squareSize;
  if (auto layout = targets::makeLayout(spec)) v.points = layout->points;
  return v;
}

SampleView sampleView(const session::Sample& smp, const session::SampleAssessment& a,
                      const std::string& dir) {
  SampleView v;
  v.id = smp.id;
  v.state = a.verdict;
  v.reason = a.reason;
  v.baseFromGripper = smp.baseFromGripper;
  v.hasCameraPose = smp.pose.has_value();
  if (smp.pose) v.cameraFromTarget = smp.pose->cameraFromTarget;
  if (a.rotationResidualDeg) v.rotationResidualDeg = *a.rotationResidualDeg;
  if (a.predictedRotationDeg) v.predictedRotationDeg = *a.predictedRotationDeg;
  if (a.predictedTranslationMm) v.predictedTranslationMm = *a.predictedTranslationMm;
  if (a.predictedPx) v.predictedPx = *a.predictedPx;
  if (a.testSigmas) v.testSigmas = *a.testSigmas;
  if (a.translationResidualMm) v.translationResidualMm = *a.translationResidualMm;
  if (!smp.image.empty()) {
    const std::filesystem::path p(smp.image);
    v.imagePath =
        p.is_absolute() || dir.empty() ? smp.image : (std::filesystem::path(dir) / p).string();
  }
  if (smp.detection && smp.detection->found) v.detectedCorners = smp.detection->imagePoints;
  return v;
}

MotionView motionView(const SceneSnapshot& snap, size_t i, size_t j,
                      const handeye::MotionInvariants& inv, const handeye::MethodResult* result) {
  const SampleView& si = snap.samples[i];
  const SampleView& sj = snap.samples[j];
  MotionView m;
  m.from = i;
  m.to = j;
  // Robot-side displacement in the base frame: D B_i = B_j.
  m.robotScrewInBase = geometry::screwFromRigid(sj.baseFromGripper * si.baseFromGripper.inverse());
  m.angleCameraDeg = inv.angleCameraDeg;
  m.angleRobotDeg = inv.angleGripperDeg;
  m.pitchCameraMm = inv.pitchCameraM * 1000.0;
  m.pitchRobotMm = inv.pitchGripperM * 1000.0;
  m.angleMismatchDeg = inv.angleMismatchDeg;
  m.pitchMismatchMm = inv.pitchMismatchM * 1000.0;
  m.inconsistent = inv.inconsistent;
  if (result != nullptr) {
    // The camera's motion carried into the base frame through the calibrated chain.
    const Rigid3 visionInBase = snap.eyeInHand
                                    ? result->world * sj.cameraFromTarget.inverse() *
                                          si.cameraFromTarget * result->world.inverse()
                                    : result->handEye * sj.cameraFromTarget *
                                          si.cameraFromTarget.inverse() * result->handEye.inverse();
    m.visionScrewInBase = geometry::screwFromRigid(visionInBase);
  }
  return m;
}

MethodView methodView(const handeye::MethodResult& r, const session::Session& s,
                      const std::map<std::string, size_t>& reportIndex) {
  MethodView mv;
  mv.name = handeye::methodName(r.method);
  mv.ok = r.ok;
  mv.error = r.error;
  mv.timeUs = r.timeUs;
  mv.rotationRmsDeg = r.spread.rotationDegRms;
  mv.translationRmsMm = r.spread.translationMRms * 1000.0;
  if (r.uncertainty.available) {
    mv.rotationSigmaDeg = r.uncertainty.rotationDeg;
    mv.translationSigmaMm = r.uncertainty.translationM * 1000.0;
  }
  mv.rotationResidualDeg.assign(s.samples.size(), std::numeric_limits<double>::quiet_NaN());
  mv.translationResidualMm.assign(s.samples.size(), std::numeric_limits<double>::quiet_NaN());
  for (size_t i = 0; i < s.samples.size(); ++i) {
    auto it = reportIndex.find(s.samples[i].id);
    if (it == reportIndex.end() || it->second >= r.spread.rotationDeg.size()) continue;
    mv.rotationResidualDeg[i] = r.spread.rotationDeg[it->second];
    mv.translationResidualMm[i] = r.spread.translationM[it->second] * 1000.0;
  }
  return mv;
}

}  // namespace

camera::CameraIntrinsics nominalCamera() { return camera::nominalIntrinsics(); }

SceneSnapshot makeSnapshot(const SnapshotInput& in) {
  SceneSnapshot snap;
  if (in.session == nullptr) return snap;
  const session::Session& s = *in.session;
  snap.eyeInHand = s.setup == handeye::Setup::EyeInHand;
  snap.title = in.title;
  snap.cameraKnown = session::intrinsicsKnown(s);
  snap.camera = snap.cameraKnown ? s.camera->intrinsics : nominalCamera();
  snap.target = targetView(s);
  snap.maxRotationResidualDeg = s.settings.maxRotationResidualDeg;
  snap.maxTranslationResidualMm = s.settings.maxTranslationResidualMm;
  snap.maxAngleMismatchDeg = s.settings.invariantAngleToleranceDeg;
  snap.maxPitchMismatchMm = s.settings.invariantPitchToleranceMm;
  snap.selectedSample = in.selectedSample;

  const handeye::HandEyeReport* report =
      in.result != nullptr && in.result->report ? &*in.result->report : nullptr;
  // The verdicts: those of the saved assessment for its method, re-assessed by the same core
  // function when another method is displayed.
  session::Assessment assessment;
  const int wanted = report == nullptr ? -1 : (in.method >= 0 ? in.method : report->selected);
  if (in.result != nullptr && in.result->assessment.method == wanted &&
      in.result->assessment.samples.size() == s.samples.size())
    assessment = in.result->assessment;
  else
    assessment = session::assessSamples(s, in.result, s.settings, wanted);
  snap.selectedMethod = assessment.method;
  const handeye::MethodResult* result =
      (report != nullptr && assessment.method >= 0 &&
       report->results[static_cast<size_t>(assessment.method)].ok)
          ? &report->results[static_cast<size_t>(assessment.method)]
          : nullptr;
  if (result != nullptr) {
    if (snap.eyeInHand) {
      snap.gripperFromCamera = result->handEye;
      snap.baseFromTarget = result->world;
    } else {
      snap.baseFromCamera = result->handEye;
      snap.gripperFromTarget = result->world;
    }
  }

  std::map<std::string, size_t> sessionIndex, reportIndex;
  for (size_t i = 0; i < s.samples.size(); ++i) {
    const session::Sample& smp = s.samples[i];
    sessionIndex[smp.id] = i;
    SampleView v = sampleView(smp, assessment.samples[i], in.sessionDir);
    if (v.detectedCorners.empty() && v.hasCameraPose) {
      v.detectedCorners = project(snap.camera, v.cameraFromTarget, snap.target.points);
      v.cornersFromPose = !v.detectedCorners.empty();
    }
    if (result != nullptr && v.hasCameraPose && snap.cameraKnown) {
      const Rigid3 cameraFromTargetSolved =
          snap.eyeInHand ? (v.baseFromGripper * result->handEye).inverse() * result->world
                         : result->handEye.inverse() * v.baseFromGripper * result->world;
      v.reprojectedCorners = project(snap.camera, cameraFromTargetSolved, snap.target.points);
    }
    snap.samples.push_back(std::move(v));
  }

  // Motions: those the solver used (its diagnostics), or, unsolved, the same motion set.
  std::vector<std::pair<std::pair<size_t, size_t>, handeye::MotionInvariants>> motions;
  if (report != nullptr) {
    for (size_t k = 0; k < report->sampleIds.size(); ++k) reportIndex[report->sampleIds[k]] = k;
    for (const auto& m : session::motionInvariantsById(*report)) {
      auto a = sessionIndex.find(m.from), b = sessionIndex.find(m.to);
      if (a != sessionIndex.end() && b != sessionIndex.end())
        motions.push_back({{a->second, b->second}, m.invariants});
    }
  } else {
    const auto used = session::poseSamples(s);
    handeye::HandEyeOptions o = s.settings.handEyeOptions(s.setup);
    // Before a solve the views show the motions the solve will use, unless that set is too
    // large to compute on every edit (all pairs of hundreds of samples): consecutive ones then.
    if (handeye::motionPairs(used.size(), o.motions).size() > 20 * in.maxMotions)
      o.motions = handeye::MotionSet::Consecutive;
    if (used.size() >= 2)
      for (const auto& inv : handeye::motionInvariants(used, o))
        motions.push_back({{sessionIndex[used[inv.from].id], sessionIndex[used[inv.to].id]}, inv});
  }
  // The inconsistent motions are drawn first when there are more than the view can hold.
  std::stable_partition(motions.begin(), motions.end(),
                        [](const auto& m) { return m.second.inconsistent; });
  if (motions.size() > in.maxMotions) motions.resize(in.maxMotions);
  std::stable_sort(motions.begin(), motions.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [pair, inv] : motions)
    snap.motions.push_back(motionView(snap, pair.first, pair.second, inv, result));

  if (report != nullptr)
    for (const auto& r : report->results) snap.methods.push_back(methodView(r, s, reportIndex));
  return snap;
}

}  // namespace hew::widgets
