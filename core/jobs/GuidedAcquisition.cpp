#include "jobs/GuidedAcquisition.h"

#include "acquisition/SimulatedCell.h"
#include "handeye/HandEye.h"
#include "session/SessionJson.h"
#include "session/SessionPipeline.h"
#include "targets/TargetLayout.h"

#include <algorithm>
#include <cmath>

namespace hew::jobs {

namespace {

bool positiveFinite(double v) { return std::isfinite(v) && v > 0.0; }

// Tsai–Lenz (closed form) refined by the nonlinear method: good enough to map a camera
// orbit to the arm, cheap, and deterministic (Ceres runs single-threaded here).
std::optional<geometry::Rigid3> estimateGripperFromCamera(
    const std::vector<handeye::PoseSample>& views) {
  if (views.size() < 3) return std::nullopt;
  handeye::HandEyeOptions o;
  o.setup = handeye::Setup::EyeInHand;
  o.methods = {handeye::Method::TsaiLenz, handeye::Method::Nonlinear};
  o.computeUncertainty = false;
  auto report = handeye::solveHandEye(views, o);
  if (!report || report->selected < 0) return std::nullopt;
  return report->results[static_cast<size_t>(report->selected)].handEye;
}

// The recommended eye-in-hand result of `s`, when it was solved over exactly `views`.
void takeSolvedMount(const session::Session& s, GuidedInput& in) {
  if (s.setup != handeye::Setup::EyeInHand || !s.result || !s.result->report) return;
  const handeye::HandEyeReport& report = *s.result->report;
  if (report.selected < 0) return;
  const auto& best = report.results[static_cast<size_t>(report.selected)];
  if (!best.ok || report.sampleIds.size() != in.views.size()) return;
  for (size_t i = 0; i < in.views.size(); ++i)
    if (report.sampleIds[i] != in.views[i].id) return;
  in.solvedGripperFromCamera = best.handEye;  // eye-in-hand: gripper_from_camera
  if (best.uncertainty.available) {
    in.rotationSigmaDeg = best.uncertainty.rotationDeg;
    return;
  }
  for (const auto& r : report.results)
    if (r.ok && r.uncertainty.available) in.rotationSigmaDeg = r.uncertainty.rotationDeg;
}

}  // namespace

bool GuidedAcquisitionOptions::check(std::string* why) const {
  auto fail = [why](const std::string& m) {
    if (why != nullptr) *why = m;
    return false;
  };
  const auto& l = limits;
  if (!(l.maxTiltDeg > 0.0 && l.maxTiltDeg < 90.0))
    return fail("the largest board tilt must be between 0 and 90 deg");
  if (!(l.minTiltDeg >= 0.0 && l.minTiltDeg < l.maxTiltDeg))
    return fail("the smallest board tilt must be at least 0 deg and below the largest");
  if (!(l.maxMoveDeg > 0.0 && l.maxMoveDeg <= 180.0))
    return fail("the largest rotation per move must be between 0 and 180 deg");
  if (!(l.imageMarginFraction >= 0.0 && l.imageMarginFraction < 0.5))
    return fail("the image margin must be a fraction in [0, 0.5)");
  if (!(l.minRadiusM >= 0.0 && l.minRadiusM < l.maxRadiusM) || !std::isfinite(l.maxRadiusM))
    return fail("the gripper reach must be a range of distances from the base axis (m)");
  if (!(l.minHeightM < l.maxHeightM) || !std::isfinite(l.minHeightM) ||
      !std::isfinite(l.maxHeightM))
    return fail("the gripper height must be a range (m)");
  if (!positiveFinite(nominalMaxMoveDeg))
    return fail("the largest move with the nominal mount must be positive");
  if (!(viewSeparationDeg >= 0.0 && viewSeparationDeg < 180.0))
    return fail("the view separation must be in [0, 180) deg");
  for (const auto& r : backOff)
    if (!positiveFinite(r.maxMoveDeg)) return fail("every back-off move must be positive (deg)");
  if (!nominalGripperFromCamera.allFinite())
    return fail("the nominal gripper_from_camera must be finite");
  if (maxFrameRetakes < 0) return fail("the number of frame retakes cannot be negative");
  return true;
}

std::vector<Retake> retakesOf(const session::Session& s) {
  std::vector<Retake> out;
  if (!s.result) return out;
  const session::Assessment& a = s.result->assessment;
  for (const std::string& id : a.verdict.retakes) {
    Retake r;
    r.id = id;
    for (size_t i = 0; i < s.samples.size(); ++i)
      if (s.samples[i].id == id) r.index = i;
    for (const auto& x : a.samples)
      if (x.id == id) r.reason = x.reason;
    out.push_back(std::move(r));
  }
  return out;
}

GuidedInput guidedInput(const session::Session& s,
                        const std::optional<camera::CameraIntrinsics>& fallbackCamera) {
  GuidedInput in;
  in.setup = s.setup;
  in.views = session::poseSamples(s);
  in.cameraKnown = session::intrinsicsKnown(s);
  if (in.cameraKnown) {
    in.camera = s.camera->intrinsics;
  } else if (fallbackCamera) {
    in.camera = fallbackCamera;
    in.cameraKnown = true;
  } else {
    in.camera = camera::nominalIntrinsics();  // as the drawings assume (a CSV import has none)
  }
  // The whole print stays in view: a detector needs the outer squares too, not only the
  // inner corners.
  if (auto layout = targets::makeLayout(s.target ? *s.target : targets::TargetSpec{})) {
    in.boardPoints = layout->points;
    for (const Eigen::Vector2d& c : acquisition::detectableCorners(*layout))
      in.boardPoints.emplace_back(c.x(), c.y(), 0.0);
  }
  takeSolvedMount(s, in);
  in.retakes = retakesOf(s);
  return in;
}

const char* mountSourceName(MountSource m) {
  switch (m) {
    case MountSource::Solved:
      return "solved";
    case MountSource::Estimated:
      return "estimate";
    case MountSource::Nominal:
      return "nominal mount";
    case MountSource::None:
      break;
  }
  return "none";
}

nlohmann::json proposalToJson(const Proposal& p) {
  const acquisition::PoseSuggestion& n = p.next();
  nlohmann::json j = {
      {"found", n.found},
      {"message", n.message},
      {"rung", p.rung},
      {"mount", mountSourceName(p.mount)},
      {"axis_in_camera", {n.axisInCamera.x(), n.axisInCamera.y(), n.axisInCamera.z()}},
      {"angle_deg", n.angleDeg},
      {"tilt_deg", n.tiltDeg},
      {"distance_m", n.distanceM},
      {"base_sample_id", n.baseSampleId}};
  if (n.baseFromGripper) j["base_from_gripper"] = session::rigidToJson16(*n.baseFromGripper);
  if (p.gripperFromCamera) j["gripper_from_camera"] = session::rigidToJson16(*p.gripperFromCamera);
  j["intrinsics_known"] = p.cameraKnown;
  j["retakes"] = nlohmann::json::array();
  for (const Retake& r : p.retakes) j["retakes"].push_back({{"id", r.id}, {"reason", r.reason}});
  return j;
}

GuidedAcquisition::GuidedAcquisition(GuidedAcquisitionOptions options)
    : options_(std::move(options)) {}

acquisition::AdvisorLimits GuidedAcquisition::rungLimits(size_t rung, MountSource mount) const {
  acquisition::AdvisorLimits l = options_.limits;
  const bool known = mount == MountSource::Solved || mount == MountSource::Estimated;
  bool keepMinTilt = true;
  if (rung == 0) {
    if (mount == MountSource::Nominal)
      l.maxMoveDeg = std::min(l.maxMoveDeg, options_.nominalMaxMoveDeg);
  } else {
    const BackOffRung& r = options_.backOff[rung - 1];
    l.maxMoveDeg = std::min(l.maxMoveDeg, r.maxMoveDeg);
    keepMinTilt = r.keepMinTilt;
  }
  if (!keepMinTilt) l.minTiltDeg = 0.0;
  // Once X is known the robot can go back to any recent view first, and the views spread.
  l.orbitFromAnySample = known;
  l.minViewSeparationDeg = known && keepMinTilt ? options_.viewSeparationDeg : 0.0;
  return l;
}

Proposal GuidedAcquisition::proposeFrom(
    const GuidedInput& in, size_t firstRung, MountSource mount,
    const std::optional<geometry::Rigid3>& gripperFromCamera) const {
  Proposal p;
  p.mount = mount;
  p.gripperFromCamera = gripperFromCamera;
  p.retakes = in.retakes;
  p.cameraKnown = in.cameraKnown;
  p.rung = rungs();
  if (!in.camera) {
    p.coverage.next.message =
        "No intrinsics: load or calibrate the camera first (the suggestion keeps the board in "
        "the image).";
    return p;
  }
  acquisition::AdvisorInput a;
  a.samples = in.views;
  a.camera = *in.camera;
  a.boardPoints = in.boardPoints;
  a.gripperFromCamera = gripperFromCamera;
  a.currentRotationSigmaDeg = in.rotationSigmaDeg;
  if (firstRung >= rungs()) {
    a.limits = rungLimits(rungs() - 1, mount);
    p.coverage = acquisition::adviseNextPose(a);
    p.coverage.next = acquisition::PoseSuggestion{};
    p.coverage.next.message =
        "Every rung of the back-off ladder was tried: no smaller move is left.";
    return p;
  }
  for (size_t rung = firstRung; rung < rungs(); ++rung) {
    a.limits = rungLimits(rung, mount);
    p.coverage = acquisition::adviseNextPose(a);
    if (p.found()) {
      p.rung = rung;
      return p;
    }
    if (in.views.empty()) break;  // "take a first sample": no limit changes that
  }
  return p;
}

Proposal GuidedAcquisition::propose(const GuidedInput& in, size_t firstRung) const {
  MountSource mount = MountSource::None;
  std::optional<geometry::Rigid3> x;
  if (in.setup == handeye::Setup::EyeInHand) {
    if (in.solvedGripperFromCamera) {
      mount = MountSource::Solved;
      x = in.solvedGripperFromCamera;
    } else if (auto estimate = estimateGripperFromCamera(in.views)) {
      mount = MountSource::Estimated;
      x = estimate;
    } else {
      mount = MountSource::Nominal;
      x = options_.nominalGripperFromCamera;
    }
  }
  return proposeFrom(in, firstRung, mount, x);
}

Proposal GuidedAcquisition::backOff(const GuidedInput& in, const Proposal& failed) const {
  return proposeFrom(in, failed.rung + 1, failed.mount, failed.gripperFromCamera);
}

Expected<Visit> GuidedAcquisition::visit(const GuidedInput& in, Proposal first, CommandedCell& cell,
                                         const geometry::Rigid3& from,
                                         const StopToken& stop) const {
  Visit out;
  for (Proposal p = std::move(first);; p = backOff(in, p)) {
    if (stop.stopRequested()) return Status::cancelled("cancelled");
    if (!p.found() || !p.next().baseFromGripper) {
      std::string why = p.next().message;
      if (p.found()) why = "the suggestion has no robot pose (eye-to-hand or no mount)";
      if (!out.refusals.empty()) why = out.refusals.back();
      return Status::degenerate("no suggested pose could be reached: " + why);
    }
    if (Status st = cell.moveTo(*p.next().baseFromGripper); !st) {
      out.refusals.push_back(st.message());
      continue;
    }
    // Look before taking, as a technician watching the live view would: when the target
    // is not seen from there, go back and try a smaller move.
    if (Status seen = cell.previewShowsTarget(); !seen) {
      out.refusals.push_back(seen.message());
      (void)cell.moveTo(from);
      continue;
    }
    out.reached = std::move(p);
    return out;
  }
}

}  // namespace hew::jobs
