#pragma once
// The simulated cell (issue 7): a virtual robot that goes where it is sent, off by its
// repeatability (each move lands at the commanded pose perturbed by σ = robotNoiseDeg per
// axis in rotation and σ = robotNoiseM per axis in translation, while it reports the
// commanded pose, as encoders of a real arm do), and a virtual camera that renders the
// target through sim/TargetRenderer at the pose the arm really reached, with a hidden true
// hand-eye X (and the target's place Z). It is the demo with no hardware, the training
// ground of the guided mode and the test bed of the recorder. Thread-safe: the GUI grabs
// from a worker while the user moves the robot.

#include "acquisition/CameraSource.h"
#include "acquisition/RobotPoseSource.h"
#include "base/Status.h"
#include "camera/CameraIntrinsics.h"
#include "geometry/Rigid3.h"
#include "handeye/HandEyeTypes.h"
#include "sim/TargetRenderer.h"
#include "targets/TargetLayout.h"
#include "targets/TargetSpec.h"

#include <nlohmann/json.hpp>

#include <array>
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <vector>

namespace hew::acquisition {

struct SimulatedCellOptions {
  handeye::Setup setup = handeye::Setup::EyeInHand;
  targets::TargetSpec target;
  camera::CameraIntrinsics camera;  // with width, height and distortion
  sim::RenderOptions render;
  double robotNoiseDeg = 0.01, robotNoiseM = 0.0001;  // repeatability, σ per axis
  // >= 0: the detected corners' noise, σ in pixels per axis: sets the render blur to 1.5 px
  // and the grey noise to 93.3·σ grey levels (calibrated in tests/core/sim: σ_grey = 28 with
  // blur 1.5 gives corners of σ ≈ 0.3 px); < 0: `render` as given.
  double imageNoisePx = -1.0;
  // Truth: gripper_from_camera (eye-in-hand) or base_from_camera (eye-to-hand), and
  // base_from_target (eye-in-hand) or gripper_from_target (eye-to-hand).
  geometry::Rigid3 handEye, world;
  unsigned seed = 1;

  bool check(std::string* why) const;
};

// The outline (board frame, z = 0) a detector needs in view: halfway between the points'
// bounding box and the print's (a chessboard's outer squares).
std::array<Eigen::Vector2d, 4> detectableCorners(const targets::TargetLayout& layout);

// The truths, camera and target of sim::defaultSyntheticOptions.
SimulatedCellOptions defaultSimulatedCell(handeye::Setup setup);

class SimulatedCell {
 public:
  static Expected<std::unique_ptr<SimulatedCell>> create(const SimulatedCellOptions& options);
  ~SimulatedCell();

  // Sends the robot (its reported base_from_gripper); refuses, and stays, when the camera
  // would not see the whole print of the target from where the arm would land.
  Status moveTo(const geometry::Rigid3& baseFromGripper);
  CameraSource& camera();
  RobotPoseSource& robot();

  // The hidden truth, with the keys of sim's ground_truth.json (no "samples": see truthSample).
  nlohmann::json groundTruth() const;
  // {"id", "base_from_gripper_true", "camera_from_target"} of the pose the arm is at now,
  // as in ground_truth.json's "samples" (for checking, never for solving).
  nlohmann::json truthSample(const std::string& id) const;
  // A pose with the whole target in view, facing it, at a distance where it fills ~60 %.
  geometry::Rigid3 homePose() const;

  const SimulatedCellOptions& options() const { return options_; }
  const camera::CameraIntrinsics& intrinsics() const { return options_.camera; }
  const targets::TargetLayout& layout() const { return layout_; }
  size_t moves() const;

 private:
  SimulatedCell() = default;
  geometry::Rigid3 cameraFromTargetAt(const geometry::Rigid3& trueBaseFromGripper) const;
  int pointsOutOfView(const geometry::Rigid3& cameraFromTarget) const;
  class Camera;
  class Robot;
  friend class Camera;
  friend class Robot;

  SimulatedCellOptions options_;
  targets::TargetLayout layout_;
  std::unique_ptr<Camera> camera_;
  std::unique_ptr<Robot> robot_;
  mutable std::mutex mutex_;
  geometry::Rigid3 commanded_, actual_;
  size_t moves_ = 0;
  std::mt19937 robotRng_;
};

}  // namespace hew::acquisition
