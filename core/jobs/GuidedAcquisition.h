#pragma once
// The one guided-acquisition policy (issue 11): which pose to take next, within which
// limits, how to back off when a suggested pose cannot be reached or does not show the
// target, which mount estimate turns the camera move into a robot pose, and which samples
// to take again. `acquire` (CLI), the GUI's guided panel and its live panel all call it, so
// that one session with one set of options gives one next pose and one retake list.
//
// A step API, not run(ProgressSink&, StopToken): acquisition is interactive. Between two
// steps a technician moves a real robot (the workbench never commands one) or clicks
// "Take sample", and the sample is recorded by the front end's own devices. So the policy
// answers questions — propose(), backOff(), visit() for a robot the workbench may command
// (the simulated cell), retakeFrame() — over a GuidedInput taken from the session, and the
// front end runs the loop. Every answer is a pure function of its input and the options
// (no clock, no random numbers), so the same session gives the same answer everywhere.
//
// The search itself is core/acquisition/NextPoseAdvisor (an orbit of the camera about the
// board centre that most raises the smallest singular value of the stacked rotation axes,
// thesis eq. 2.22). The policy around it:
//  - the mount: X = gripper_from_camera (eye-in-hand) from the session's result when it was
//    solved over exactly the current views, else a quick estimate (Tsai–Lenz + nonlinear)
//    from 3 views on, else a nominal mount (the camera along the flange, 5 cm ahead);
//  - the ladder: rung 0 moves up to limits.maxMoveDeg (nominalMaxMoveDeg while the mount is
//    nominal), with the lower tilt bound and, once X is known, the view separation; the
//    back-off rungs use smaller moves and drop the lower tilt bound (a soft limit). The hard
//    limits (the largest tilt and move, the reach box, the image margin) hold on every rung;
//  - the retakes: the ids the session's assessment lists (session::Verdict::retakes, with
//    the sample's reason from session::Assessment), never a verdict of its own.

#include "acquisition/NextPoseAdvisor.h"
#include "base/Progress.h"
#include "base/Status.h"
#include "camera/CameraIntrinsics.h"
#include "geometry/Rigid3.h"
#include "handeye/HandEyeTypes.h"
#include "session/Session.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace hew::jobs {

// One rung of the back-off ladder after rung 0.
struct BackOffRung {
  double maxMoveDeg = 20.0;  // clamped to limits.maxMoveDeg
  bool keepMinTilt = true;   // false: the lower tilt bound (and the view separation) is dropped
};

struct GuidedAcquisitionOptions {
  // Defaults: tilt 20–45° (views near fronto-parallel determine the board's tilt poorly,
  // steep ones blur the corners), moves up to 90° once X is estimated (a larger rotation
  // conditions X better, thesis §2.6), the reach box and margin of AdvisorLimits.
  acquisition::AdvisorLimits limits = [] {
    acquisition::AdvisorLimits l;
    l.minTiltDeg = 20.0;
    l.maxTiltDeg = 45.0;
    l.maxMoveDeg = 90.0;
    return l;
  }();
  double nominalMaxMoveDeg = 20.0;  // rung 0 while the mount is the nominal guess
  // Once X is solved or estimated, refuse views within this angle of one taken (0 = off).
  double viewSeparationDeg = 10.0;
  std::vector<BackOffRung> backOff = {
      {25.0, true}, {15.0, true}, {40.0, false}, {20.0, false}, {8.0, false}};
  // Eye-in-hand guess of gripper_from_camera until 3 views give an estimate.
  geometry::Rigid3 nominalGripperFromCamera{Eigen::Matrix3d::Identity(),
                                            Eigen::Vector3d(0.0, 0.0, 0.05)};
  // A recorded sample whose own frame misses the target (the preview saw it) is taken again
  // at most this many times in a run.
  int maxFrameRetakes = 5;

  bool check(std::string* why) const;
};

// A sample the assessment says to take again.
struct Retake {
  size_t index = 0;  // into session.samples
  std::string id, reason;
};

// What the policy looks at, taken from a session (guidedInput) on the caller's thread.
struct GuidedInput {
  handeye::Setup setup = handeye::Setup::EyeInHand;
  std::vector<handeye::PoseSample> views;  // used samples (detected, with a pose), in order
  std::optional<camera::CameraIntrinsics> camera;
  // The camera is real (session::intrinsicsKnown, or the caller's fallback), not the nominal
  // one assumed until the intrinsics are loaded or calibrated.
  bool cameraKnown = false;
  // Target frame, metres: the layout's points and the outline a detector needs in view.
  std::vector<Eigen::Vector3d> boardPoints;
  // The session's result, when it was solved over exactly `views` (eye-in-hand only).
  std::optional<geometry::Rigid3> solvedGripperFromCamera;
  double rotationSigmaDeg = 0.0;  // 1σ of X's rotation in that result (0 = unknown)
  std::vector<Retake> retakes;
};

// The input for `s`. `fallbackCamera` is used when the session has no intrinsics yet (the
// live panel's simulated cell), else camera::nominalIntrinsics(); a session without a
// target assumes the default TargetSpec (both as the GUI's drawings do).
GuidedInput guidedInput(const session::Session& s,
                        const std::optional<camera::CameraIntrinsics>& fallbackCamera = {});

// The retake list of `s`: its result's verdict, in the verdict's order ({} when unsolved).
std::vector<Retake> retakesOf(const session::Session& s);

enum class MountSource { None, Solved, Estimated, Nominal };
const char* mountSourceName(MountSource m);

struct Proposal {
  acquisition::CoverageReport coverage;  // coverage.next is the suggestion (found or why not)
  size_t rung = 0;                       // the ladder rung that gave it; rungs() when none did
  MountSource mount = MountSource::None;
  std::optional<geometry::Rigid3> gripperFromCamera;  // the mount the robot pose assumes
  std::vector<Retake> retakes;
  bool cameraKnown = false;  // GuidedInput::cameraKnown: false when it assumed nominal intrinsics

  bool found() const { return coverage.next.found; }
  const acquisition::PoseSuggestion& next() const { return coverage.next; }
};

// What visit() needs of a robot the workbench may command (the simulated cell).
class CommandedCell {
 public:
  virtual ~CommandedCell() = default;
  virtual Status moveTo(const geometry::Rigid3& baseFromGripper) = 0;
  // Ok when a fresh frame from where the robot is shows the target; else why not.
  virtual Status previewShowsTarget() = 0;
};

// {"found", "message", "rung", "mount", "axis_in_camera", "angle_deg", "tilt_deg",
// "distance_m", "base_sample_id", "base_from_gripper" (16 numbers, row-major, when known),
// "gripper_from_camera" (the mount it assumes), "retakes": [{"id", "reason"}],
// "intrinsics_known" (false: the suggestion assumed nominal intrinsics)}: what
// `acquire --suggest` writes.
nlohmann::json proposalToJson(const Proposal& p);

struct Visit {
  Proposal reached;                   // the proposal the robot is at (its rung: the back-offs)
  std::vector<std::string> refusals;  // why each earlier rung was not used
};

class GuidedAcquisition {
 public:
  explicit GuidedAcquisition(GuidedAcquisitionOptions options = {});
  const GuidedAcquisitionOptions& options() const { return options_; }
  bool check(std::string* why) const { return options_.check(why); }
  size_t rungs() const { return options_.backOff.size() + 1; }

  // The next pose for `in`: the first rung, from `firstRung` on, whose search finds one.
  Proposal propose(const GuidedInput& in, size_t firstRung = 0) const;
  // After `failed` could not be used (unreachable, or the target was not seen from there):
  // the proposal of the next rungs, with the same mount.
  Proposal backOff(const GuidedInput& in, const Proposal& failed) const;
  // Sends `cell` to `first` (a proposal for `in`) and looks; when the pose is refused or
  // the preview misses the target, goes back to `from` and backs off, down the ladder.
  // Fails (Degenerate) when no rung can be reached, Cancelled on a stop between rungs.
  Expected<Visit> visit(const GuidedInput& in, Proposal first, CommandedCell& cell,
                        const geometry::Rigid3& from, const StopToken& stop) const;
  // Whether a recorded sample whose frame missed the target is taken again, after
  // `retakesSoFar` such retakes in this run.
  bool retakeFrame(int retakesSoFar) const { return retakesSoFar < options_.maxFrameRetakes; }

 private:
  acquisition::AdvisorLimits rungLimits(size_t rung, MountSource mount) const;
  Proposal proposeFrom(const GuidedInput& in, size_t firstRung, MountSource mount,
                       const std::optional<geometry::Rigid3>& gripperFromCamera) const;
  GuidedAcquisitionOptions options_;
};

}  // namespace hew::jobs
