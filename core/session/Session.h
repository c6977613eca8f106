#pragma once
// The session: everything a calibration needs, saved as one versioned JSON file
// (README "Session file"). Samples keep their ids and places for ever: a failed detection
// changes a sample's state, never the pairing of images and robot poses.

#include "camera/CameraIntrinsics.h"
#include "geometry/Rigid3.h"
#include "handeye/HandEye.h"
#include "session/CalibrationResult.h"
#include "targets/TargetDetection.h"
#include "targets/TargetSpec.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace hew::session {

// 2: typed "settings" (schema 1 kept the workbench's under notes.workbench) and a typed "result".
// 3: statistical thresholds (the fixed 0.5° / 2 mm defaults of schema 2 become "no tolerance"),
//    automatic outlier rejection and the samples' "keep" flag.
inline constexpr int kSessionSchemaVersion = 3;

enum class SampleState {
  Pending,   // not detected yet
  Detected,  // usable: detection and camera_from_target available
  Rejected,  // the pipeline could not use it (reason says why)
  Excluded   // the user left it out (reason says why)
};
const char* sampleStateName(SampleState s);  // "pending", "detected", "rejected", "excluded"
std::optional<SampleState> sampleStateFromName(const std::string& name);

// The pose of the target estimated for one sample (or given by an importer).
struct SamplePose {
  geometry::Rigid3 cameraFromTarget;
  std::string source = "estimated";  // "estimated" (PnP on the detection) or "given" (imported)
  std::string method;    // estimated: "opencv" or the core/pose method that gave the pose
  std::string fallback;  // why the chosen pose method was not used ("" when it was)
  double reprojectionRmsPx = 0.0;
  bool ambiguous = false;
  double secondSolutionRmsPx = 0.0;          // the other IPPE solution (planar targets)
  std::vector<Eigen::Vector2d> residualsPx;  // per detected point, projected − detected
};

struct Sample {
  std::string id;     // stable, unique in the session
  std::string image;  // relative to the session file's folder ("" when none)
  geometry::Rigid3 baseFromGripper;
  SampleState state = SampleState::Pending;
  std::string reason;  // for rejected / excluded
  std::optional<targets::TargetDetection> detection;
  std::optional<SamplePose> pose;
  // The user included it again after an automatic exclusion: never excluded automatically.
  bool keep = false;
  // Fields this version does not read (another program's, a newer version's): saved back.
  nlohmann::json extra;
};

struct CameraInfo {
  camera::CameraIntrinsics intrinsics;
  std::string source;             // "file:<path>", "calibrated", "given", "ground-truth"
  double calibrationRmsPx = 0.0;  // when calibrated
};

// How a calibration of this session is solved and judged. Saved with the session, so the
// CLI, the report and the GUI use the same settings for the same file.
struct CalibrationSettings {
  handeye::MotionSet motions = handeye::MotionSet::Auto;
  std::vector<handeye::Method> methods = handeye::HandEyeOptions::defaultMethods();
  // The flags are statistical: a used sample beyond 3σ of the estimated noise (for the whole
  // set, handeye/Outliers.h) is flagged. A tolerance, when given (> 0), also flags a sample
  // whose pose the other samples predict farther than it (leave-one-out prediction error of
  // the recommended method). 0: no tolerance.
  double maxRotationResidualDeg = 0.0;
  double maxTranslationResidualMm = 0.0;
  bool rejectOutliers = true;  // exclude samples beyond 3σ automatically (listed, with reasons)
  double invariantAngleToleranceDeg = 1.0;  // screw invariants, eq. 2.22–2.23
  double invariantPitchToleranceMm = 10.0;
  bool refine = true;  // image-space refinement when the session has images
  bool refineIntrinsics = false;

  bool check(std::string* why) const;
  bool operator==(const CalibrationSettings&) const = default;
  handeye::HandEyeOptions handEyeOptions(handeye::Setup setup) const;
};

struct Session {
  int schemaVersion = kSessionSchemaVersion;
  handeye::Setup setup = handeye::Setup::EyeInHand;
  std::optional<targets::TargetSpec> target;
  std::optional<CameraInfo> camera;
  std::vector<Sample> samples;
  CalibrationSettings settings;
  std::optional<CalibrationResult>
      result;            // the last calibration (saved as `calibrate --json` writes it)
  nlohmann::json notes;  // free user data kept as is (sim: the ground-truth file name)
  nlohmann::json extra;  // top-level fields this version does not read: saved back as they were

  const Sample* find(const std::string& id) const;
  size_t count(SampleState s) const;
  Sample* find(const std::string& id);
};

// Whether the session's intrinsics are real: loaded from a file, calibrated, given by the user
// or the simulated cell's ground truth, and valid. False with no intrinsics, or for a guess
// (source "nominal", or any source not listed in CameraInfo). The guided checklist, the drawings
// and `acquire --suggest` all ask this, so no front end ticks a nominal 600 px as done.
bool intrinsicsKnown(const Session& s);

}  // namespace hew::session
