#include "widgets/SnapshotFactory.h"

#include "geometry/Rotation.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace hew::widgets {

namespace {
constexpr double kDeg = 180.0 / M_PI;

std::string fmt(double v, int precision) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(precision);
  s << v;
  return s.str();
}
}  // namespace

std::vector<handeye::PoseSample> usedSamples(const std::vector<SampleInput>& samples) {
  std::vector<handeye::PoseSample> out;
  for (const auto& s : samples)
    if (!s.excluded && !s.rejected) out.push_back(s.pose);
  return out;
}

SceneSnapshot makeSnapshot(const SnapshotInput& in) {
  SceneSnapshot snap;
  snap.eyeInHand = in.setup == handeye::Setup::EyeInHand;
  snap.title = in.title;
  snap.camera = in.camera;
  snap.target = in.target;
  if (snap.target.points.empty())
    snap.target.points = chessboardPoints(snap.target.cols, snap.target.rows, snap.target.squareM);
  snap.maxRotationResidualDeg = in.maxRotationResidualDeg;
  snap.maxTranslationResidualMm = in.maxTranslationResidualMm;
  snap.maxAngleMismatchDeg = in.invariantAngleToleranceDeg;
  snap.maxPitchMismatchMm = in.invariantPitchToleranceMm;
  snap.selectedSample = in.selectedSample;

  const handeye::HandEyeReport* report = in.report;
  const int selected = report == nullptr ? -1
                       : (in.method >= 0 && in.method < static_cast<int>(report->results.size())) ? in.method
                                                                                                   : report->selected;
  const handeye::MethodResult* result =
      (report != nullptr && selected >= 0 && report->results[static_cast<size_t>(selected)].ok)
          ? &report->results[static_cast<size_t>(selected)]
          : nullptr;
  snap.selectedMethod = selected;
  if (result != nullptr) {
    if (snap.eyeInHand) {
      snap.gripperFromCamera = result->gripperFromCamera;
      snap.baseFromTarget = result->baseFromTarget;
    } else {
      snap.baseFromCamera = result->baseFromCamera;
      snap.gripperFromTarget = result->gripperFromTarget;
    }
  }

  // Sample index in the report (by id) → position in the session.
  std::map<std::string, size_t> reportIndex;
  if (report != nullptr)
    for (size_t k = 0; k < report->sampleIds.size(); ++k) reportIndex[report->sampleIds[k]] = k;
  std::map<std::string, bool> flagged;
  if (report != nullptr)
    for (const auto& id : report->diagnostics.inconsistentSamples) flagged[id] = true;

  for (const auto& s : in.samples) {
    SampleView v;
    v.id = s.pose.id;
    v.baseFromGripper = s.pose.baseFromGripper;
    v.cameraFromTarget = s.pose.cameraFromTarget;
    v.hasCameraPose = !s.rejected;
    v.imagePath = s.imagePath;
    v.detectedCorners = s.detectedCorners;
    if (s.rejected) {
      v.state = SampleState::Rejected;
      v.reason = s.reason.empty() ? "no camera pose" : s.reason;
    } else if (s.excluded) {
      v.state = SampleState::Excluded;
      v.reason = s.reason.empty() ? "excluded by the user" : s.reason;
    }
    if (result != nullptr) {
      auto it = reportIndex.find(v.id);
      if (it != reportIndex.end() && it->second < result->spread.rotationDeg.size()) {
        v.rotationResidualDeg = result->spread.rotationDeg[it->second];
        v.translationResidualMm = result->spread.translationM[it->second] * 1000.0;
      }
    }
    if (v.state == SampleState::Good) {
      std::string why;
      if (flagged.count(v.id) != 0) {
        v.state = SampleState::Inconsistent;
        why = "its motions break the screw invariants (eq. 2.22-2.23): robot and camera disagree";
      }
      if (std::isfinite(v.rotationResidualDeg) && v.rotationResidualDeg > in.maxRotationResidualDeg) {
        if (v.state == SampleState::Good) v.state = SampleState::OverThreshold;
        why += (why.empty() ? "" : "; ") + std::string("rotation residual ") + fmt(v.rotationResidualDeg, 3) +
               " deg > " + fmt(in.maxRotationResidualDeg, 3);
      }
      if (std::isfinite(v.translationResidualMm) && v.translationResidualMm > in.maxTranslationResidualMm) {
        if (v.state == SampleState::Good) v.state = SampleState::OverThreshold;
        why += (why.empty() ? "" : "; ") + std::string("translation residual ") + fmt(v.translationResidualMm, 2) +
               " mm > " + fmt(in.maxTranslationResidualMm, 2);
      }
      v.reason = why;
    }
    if (v.detectedCorners.empty() && in.camera.known && v.hasCameraPose) {
      for (const auto& p : snap.target.points) {
        const Eigen::Vector3d q = v.cameraFromTarget * p;
        if (q.z() <= 1e-6) continue;
        v.detectedCorners.emplace_back(in.camera.fx * q.x() / q.z() + in.camera.cx, in.camera.fy * q.y() / q.z() + in.camera.cy);
      }
      v.cornersFromPose = !v.detectedCorners.empty();
    }
    // Reprojected corners through the solved chain need intrinsics and a layout.
    if (result != nullptr && in.camera.known && v.hasCameraPose) {
      Rigid3 cameraFromTargetSolved;
      if (snap.eyeInHand)
        cameraFromTargetSolved = (v.baseFromGripper * result->gripperFromCamera).inverse() * result->baseFromTarget;
      else
        cameraFromTargetSolved = result->baseFromCamera.inverse() * v.baseFromGripper * result->gripperFromTarget;
      for (const auto& p : snap.target.points) {
        const Eigen::Vector3d q = cameraFromTargetSolved * p;
        if (q.z() <= 1e-6) continue;
        v.reprojectedCorners.emplace_back(in.camera.fx * q.x() / q.z() + in.camera.cx,
                                          in.camera.fy * q.y() / q.z() + in.camera.cy);
      }
    }
    snap.samples.push_back(std::move(v));
  }

  // Motions between consecutive used samples, with their screws in the base frame.
  std::vector<size_t> used;
  for (size_t i = 0; i < in.samples.size(); ++i)
    if (!in.samples[i].excluded && !in.samples[i].rejected) used.push_back(i);
  for (size_t k = 1; k < used.size(); ++k) {
    const size_t i = used[k - 1], j = used[k];
    const auto& si = in.samples[i].pose;
    const auto& sj = in.samples[j].pose;
    MotionView m;
    m.from = i;
    m.to = j;
    // Robot-side displacement in the base frame: D B_i = B_j.
    const Rigid3 robotInBase = sj.baseFromGripper * si.baseFromGripper.inverse();
    m.robotScrewInBase = geometry::screwFromRigid(robotInBase);
    // The motions A and B of AX = XB (eq. 2.2–2.3); eye-to-hand uses gripperFromBase.
    const Rigid3 a = sj.cameraFromTarget * si.cameraFromTarget.inverse();
    const Rigid3 b = snap.eyeInHand ? sj.baseFromGripper.inverse() * si.baseFromGripper
                                    : sj.baseFromGripper * si.baseFromGripper.inverse();
    const auto ia = geometry::screwInvariants(a);
    const auto ib = geometry::screwInvariants(b);
    m.angleCameraDeg = ia.angle * kDeg;
    m.angleRobotDeg = ib.angle * kDeg;
    m.pitchCameraMm = ia.pitch * 1000.0;
    m.pitchRobotMm = ib.pitch * 1000.0;
    m.angleMismatchDeg = std::abs(m.angleCameraDeg - m.angleRobotDeg);
    // Near π the axis sign (and with it the pitch sign) is ambiguous: compare magnitudes.
    const bool nearPi = ia.angle > M_PI - 10.0 / kDeg || ib.angle > M_PI - 10.0 / kDeg;
    m.pitchMismatchMm = nearPi ? std::abs(std::abs(m.pitchCameraMm) - std::abs(m.pitchRobotMm))
                               : std::abs(m.pitchCameraMm - m.pitchRobotMm);
    m.inconsistent = m.angleMismatchDeg > in.invariantAngleToleranceDeg || m.pitchMismatchMm > in.invariantPitchToleranceMm;
    if (result != nullptr) {
      Rigid3 visionInBase;
      if (snap.eyeInHand)
        visionInBase = result->baseFromTarget * sj.cameraFromTarget.inverse() * si.cameraFromTarget *
                       result->baseFromTarget.inverse();
      else
        visionInBase = result->baseFromCamera * sj.cameraFromTarget * si.cameraFromTarget.inverse() *
                       result->baseFromCamera.inverse();
      m.visionScrewInBase = geometry::screwFromRigid(visionInBase);
    }
    snap.motions.push_back(m);
  }

  if (report != nullptr) {
    for (const auto& r : report->results) {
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
      mv.rotationResidualDeg.assign(in.samples.size(), std::numeric_limits<double>::quiet_NaN());
      mv.translationResidualMm.assign(in.samples.size(), std::numeric_limits<double>::quiet_NaN());
      for (size_t i = 0; i < in.samples.size(); ++i) {
        auto it = reportIndex.find(in.samples[i].pose.id);
        if (it == reportIndex.end() || it->second >= r.spread.rotationDeg.size()) continue;
        mv.rotationResidualDeg[i] = r.spread.rotationDeg[it->second];
        mv.translationResidualMm[i] = r.spread.translationM[it->second] * 1000.0;
      }
      snap.methods.push_back(std::move(mv));
    }
  }
  return snap;
}

}  // namespace hew::widgets
