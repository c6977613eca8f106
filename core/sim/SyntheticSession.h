#pragma once
// A synthetic calibration session with its ground truth: robot poses, camera views of a
// target rendered to PNG images, and the truth in ground_truth.json (README "Synthetic
// sessions"). Eye-in-hand: the camera rides on the gripper (truth gripper_from_camera and
// base_from_target); eye-to-hand: the camera is fixed and the target rides on the gripper
// (truth base_from_camera and gripper_from_target).

#include "base/Progress.h"
#include "base/Status.h"
#include "camera/CameraIntrinsics.h"
#include "geometry/Rigid3.h"
#include "handeye/HandEyeTypes.h"
#include "session/Session.h"
#include "sim/TargetRenderer.h"
#include "targets/TargetSpec.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace hew::sim {

struct SyntheticSessionOptions {
  handeye::Setup setup = handeye::Setup::EyeInHand;
  targets::TargetSpec target;
  camera::CameraIntrinsics camera;  // with width, height and distortion
  RenderOptions render;
  int samples = 15;
  unsigned seed = 1;
  // Views: camera at `minDistanceM`..`maxDistanceM` from the print's centre, its axis
  // tilted from the print's normal by `minTiltDeg`..`maxTiltDeg`, rolled by up to `maxRollDeg`.
  double minDistanceM = 0.0,
         maxDistanceM = 0.0;  // 0: from the target size (fills ~60 % of the image)
  double minTiltDeg = 15.0, maxTiltDeg = 40.0, maxRollDeg = 60.0;
  // Robot repeatability: each recorded base_from_gripper is the true one perturbed by a
  // rotation of σ = robotNoiseDeg (per axis) and a translation of σ = robotNoiseM (per axis).
  double robotNoiseDeg = 0.0, robotNoiseM = 0.0;
  // Truth (defaults: a camera 6 cm off the flange looking along it, a board 0.6 m ahead).
  geometry::Rigid3 handEye;  // gripper_from_camera (eye-in-hand) or base_from_camera (eye-to-hand)
  geometry::Rigid3 world;    // base_from_target (eye-in-hand) or gripper_from_target (eye-to-hand)
  bool writeIntrinsics = true;  // store the true intrinsics in the session ("ground-truth")

  bool check(std::string* why) const;
};

// Default truths (fixed numbers, documented in README).
SyntheticSessionOptions defaultSyntheticOptions(handeye::Setup setup);

struct SyntheticSession {
  session::Session session;
  nlohmann::json groundTruth;
  std::vector<cv::Mat> images;  // one per sample
};

// Generates the views and renders the images (no files).
Expected<SyntheticSession> generateSyntheticSession(const SyntheticSessionOptions& options,
                                                    ProgressSink& progress, const StopToken& stop);

// Writes DIR/session.json, DIR/ground_truth.json and DIR/images/<id>.png.
Status writeSyntheticSession(const SyntheticSession& s, const std::string& dir);

}  // namespace hew::sim
