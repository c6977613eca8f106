#pragma once
// The set-up of `acquire` (AcquireCommand.cpp): its flags, and the session and sources a run
// works with — the session extended or created, the simulated cell (with its hidden truth
// carried on in ground_truth.json) or the camera and robot devices, the camera settings and
// the detector the guided policy needs.

#include "acquisition/CameraSource.h"
#include "acquisition/RobotPoseSource.h"
#include "acquisition/SimulatedCell.h"
#include "base/Status.h"
#include "cli/TargetArgs.h"
#include "jobs/GuidedAcquisition.h"
#include "session/PoseCsv.h"
#include "session/Session.h"
#include "targets/TargetDetector.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace hew::cli {

inline const acquisition::AdvisorLimits kPolicyLimits = jobs::GuidedAcquisitionOptions{}.limits;

struct AcquireArgs {
  std::string session, camera, robot, setup, intrinsics;
  TargetArgs target;
  int count = -1;  // -1: 15 with the simulated cell, until stopped otherwise
  bool autoPoses = false, listCameras = false;
  unsigned simSeed = 1;
  double imageNoisePx = 0.3, robotNoiseMm = 0.1, robotNoiseDeg = 0.01;
  double minTiltDeg = kPolicyLimits.minTiltDeg, maxTiltDeg = kPolicyLimits.maxTiltDeg,
         maxMoveDeg = kPolicyLimits.maxMoveDeg;
  double maxMotionDeg = 0.05, maxMotionMm = 0.2, frameTimeout = 2.0, interval = -1;
  std::string preset, robotDirection, units, rotation;
  double exposureUs = 0, gain = std::nan("");
  std::string pixelFormat, region;
  std::string suggest;  // --suggest FILE
};

// Everything a run works with: the session, its sources and the detector.
struct AcquireRun {
  std::string path;  // the session file
  std::filesystem::path dir, truthPath;
  bool existed = false, sim = false;
  double frameTimeoutS = 2.0;
  session::Session s;
  handeye::Setup setup = handeye::Setup::EyeInHand;
  std::optional<targets::TargetSpec> target;
  std::optional<camera::CameraIntrinsics> intrinsics;
  session::RobotPoseFormat format;
  acquisition::CameraSettings settings;
  std::unique_ptr<acquisition::SimulatedCell> cell;
  std::unique_ptr<acquisition::CameraSource> ownCamera;
  std::unique_ptr<acquisition::RobotPoseSource> ownRobot;
  std::unique_ptr<targets::TargetDetector> detector;  // with --auto-poses
  nlohmann::json truth;                               // the simulated cell's
  acquisition::CameraSource* camera = nullptr;
  acquisition::RobotPoseSource* robot = nullptr;
};

// SESSION as given: a .json file, or a folder holding session.json.
std::string sessionFile(const std::string& arg);

// Checks the flags, opens (or creates) the session and the sources, configures the camera
// and, with --auto-poses, the detector. Every failure is bad input or set-up (exit 2).
Status setUpAcquisition(const AcquireArgs& a, AcquireRun& r);

}  // namespace hew::cli
