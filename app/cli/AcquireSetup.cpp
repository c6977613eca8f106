#include "cli/AcquireSetup.h"

#include "acquisition/ManualRobot.h"
#include "base/JsonRead.h"
#include "camera/IntrinsicsIo.h"
#include "session/SessionJson.h"

#include <fstream>
#include <iostream>

namespace hew::cli {

namespace fs = std::filesystem;

std::string sessionFile(const std::string& arg) {
  if (fs::path(arg).extension() == ".json") return arg;
  return (fs::path(arg) / "session.json").string();
}

namespace {

using acquisition::SimulatedCell;

Expected<session::RobotPoseFormat> robotFormat(const AcquireArgs& a) {
  session::RobotPoseFormat f;
  if (!a.preset.empty()) {
    auto p = session::RobotPoseFormat::preset(a.preset);
    if (!p) return p.status();
    f = *p;
  }
  if (!a.robotDirection.empty() &&
      !session::RobotPoseFormat::parseDirection(a.robotDirection, &f.direction))
    return Status::invalidInput("--robot-direction must be base_from_gripper or gripper_from_base");
  if (!a.units.empty() && !session::RobotPoseFormat::parseUnits(a.units, &f.units))
    return Status::invalidInput("--units must be m or mm");
  if (!a.rotation.empty() && !session::RobotPoseFormat::parseRotation(a.rotation, &f.rotation))
    return Status::invalidInput(
        "--rotation must be quaternion-xyzw, quaternion-wxyz, rotvec, euler-xyz-deg, "
        "euler-zyx-deg, "
        "euler-intrinsic-xyz-deg, matrix-row-major, matrix4-row-major or matrix4-column-major");
  return f;
}

Expected<acquisition::CameraSettings> cameraSettings(const AcquireArgs& a) {
  acquisition::CameraSettings s;
  if (a.exposureUs > 0) s.exposureUs = a.exposureUs;
  if (std::isfinite(a.gain)) s.gain = a.gain;
  s.pixelFormat = a.pixelFormat;
  if (!a.region.empty()) {
    auto v = acquisition::numbersFromText(a.region);
    if (!v || v->size() != 4)
      return Status::invalidInput("--region must be x,y,width,height (pixels)");
    s.region = cv::Rect(static_cast<int>((*v)[0]), static_cast<int>((*v)[1]),
                        static_cast<int>((*v)[2]), static_cast<int>((*v)[3]));
  }
  std::string why;
  if (!s.check(&why)) return Status::invalidInput(why);
  return s;
}

Status checkArgs(const AcquireArgs& a) {
  if (a.session.empty() || a.camera.empty() || a.robot.empty())
    return Status::invalidInput("acquire needs SESSION, --camera and --robot (or --list-cameras)");
  const bool sim = a.camera == "sim";
  if (sim != (a.robot == "sim"))
    return Status::invalidInput("the simulated cell gives both: use --camera sim with --robot sim");
  if (sim && !a.autoPoses)
    return Status::invalidInput(
        "nobody jogs the simulated robot here: add --auto-poses (or use the GUI's live view)");
  if (a.count == 0 || a.count < -1 || a.count > 500)
    return Status::invalidInput("--count must be 1..500");
  return Status::ok();
}

Status parseInputs(const AcquireArgs& a, AcquireRun& r) {
  auto format = robotFormat(a);
  if (!format) return format.status();
  r.format = *format;
  auto settings = cameraSettings(a);
  if (!settings) return settings.status();
  r.settings = *settings;
  if (!a.setup.empty() && !handeye::parseSetup(a.setup, &r.setup))
    return Status::invalidInput("--setup must be eye-in-hand or eye-to-hand");
  if (a.target.given()) {
    auto t = a.target.spec();
    if (!t) return t.status();
    r.target = *t;
  }
  if (!a.intrinsics.empty()) {
    std::error_code ec;
    auto k = fs::exists(a.intrinsics, ec) ? camera::loadIntrinsics(a.intrinsics)
                                          : camera::intrinsicsFromList(a.intrinsics);
    if (!k) return Status::invalidInput("--intrinsics: " + k.status().message());
    r.intrinsics = *k;
  }
  return Status::ok();
}

// The session: extended when it exists, else created.
Status openSession(const AcquireArgs& a, AcquireRun& r) {
  r.path = sessionFile(a.session);
  r.dir = fs::absolute(fs::path(r.path)).parent_path();
  r.truthPath = r.dir / "ground_truth.json";
  std::error_code ec;
  r.existed = fs::exists(r.path, ec);
  if (!r.existed) {
    fs::create_directories(r.dir, ec);
    if (ec) return Status::ioError("cannot create " + r.dir.string() + ": " + ec.message());
    r.s.setup = r.setup;
    return Status::ok();
  }
  auto loaded = session::loadSession(r.path);
  if (!loaded) return loaded.status();
  r.s = std::move(*loaded);
  if (!a.setup.empty() && r.s.setup != r.setup)
    return Status::invalidInput(r.path + " is a " + handeye::setupName(r.s.setup) +
                                " session, not " + a.setup);
  r.setup = r.s.setup;
  if (r.target && r.s.target &&
      session::targetToJson(*r.target) != session::targetToJson(*r.s.target))
    return Status::invalidInput(r.path + " was recorded with another target (" +
                                r.s.target->describe() + ")");
  if (!r.target && r.s.target) r.target = r.s.target;
  return Status::ok();
}

// The truth of an extended simulated session must be that of this cell; its samples carry on.
Status continueTruth(AcquireRun& r) {
  r.truth = r.cell->groundTruth();
  r.truth["samples"] = nlohmann::json::array();
  std::error_code ec;
  if (!r.existed || !fs::exists(r.truthPath, ec)) return Status::ok();
  auto read = readJsonFile(r.truthPath.string(), r.truthPath.string());
  const nlohmann::json old = read ? *read : nlohmann::json();
  nlohmann::json oldCell = old;
  if (oldCell.is_object()) oldCell.erase("samples");
  nlohmann::json newCell = r.truth;
  newCell.erase("samples");
  if (oldCell != newCell)
    return Status::invalidInput(r.truthPath.string() +
                                " belongs to another simulated cell: extend it with the same "
                                "options");
  if (old.contains("samples")) r.truth["samples"] = old["samples"];
  return Status::ok();
}

Status openSimulatedCell(const AcquireArgs& a, AcquireRun& r) {
  if (r.setup != handeye::Setup::EyeInHand)
    return Status::invalidInput(
        "--auto-poses moves the camera about the board: the simulated cell supports eye-in-hand "
        "here");
  acquisition::SimulatedCellOptions o = acquisition::defaultSimulatedCell(r.setup);
  if (r.target) o.target = *r.target;
  if (r.intrinsics) o.camera = *r.intrinsics;
  if (o.camera.width <= 0 || o.camera.height <= 0) {
    o.camera.width = 640;
    o.camera.height = 480;
  }
  o.seed = a.simSeed;
  o.imageNoisePx = a.imageNoisePx;
  o.robotNoiseM = a.robotNoiseMm * 1e-3;
  o.robotNoiseDeg = a.robotNoiseDeg;
  auto c = SimulatedCell::create(o);
  if (!c) return c.status();
  r.cell = std::move(*c);
  if (Status st = continueTruth(r); !st) return st;
  if (!r.target) r.target = o.target;
  if (!r.s.target) r.s.target = o.target;
  if (!r.s.camera) r.s.camera = session::CameraInfo{o.camera, "ground-truth", 0.0};
  if (!r.s.notes.is_object()) r.s.notes = nlohmann::json::object();
  r.s.notes["ground_truth"] = "ground_truth.json";
  r.s.notes["generator"] = "handeye-workbench acquire (simulated cell)";
  r.camera = &r.cell->camera();
  r.robot = &r.cell->robot();
  return Status::ok();
}

Status openDevices(const AcquireArgs& a, AcquireRun& r) {
  auto c = acquisition::openCamera(a.camera);
  if (!c) return c.status();
  r.ownCamera = std::move(*c);
  auto rob = acquisition::openRobot(a.robot, r.format);
  if (!rob) return rob.status();
  r.ownRobot = std::move(*rob);
  if (!r.s.target && r.target) r.s.target = r.target;
  if (r.intrinsics) r.s.camera = session::CameraInfo{*r.intrinsics, "given", 0.0};
  if (!r.s.notes.is_object()) r.s.notes = nlohmann::json::object();
  r.s.notes["acquired_with"] = {
      {"camera", a.camera}, {"robot", a.robot}, {"camera_description", r.ownCamera->description()}};
  r.camera = r.ownCamera.get();
  r.robot = r.ownRobot.get();
  return Status::ok();
}

// Camera settings, and the detector the guided policy needs (the target and intrinsics).
Status configure(const AcquireArgs& a, AcquireRun& r) {
  const acquisition::CameraSettings& cs = r.settings;
  if (cs.exposureUs || cs.gain || !cs.pixelFormat.empty() || cs.region) {
    if (Status st = r.camera->configure(cs); !st)
      return Status::invalidInput("camera settings: " + st.message());
  }
  std::cerr << "camera: " << r.camera->description() << "\nrobot: " << r.robot->status() << "\n";
  if (!a.autoPoses) return Status::ok();
  if (!r.target || !r.s.camera)
    return Status::invalidInput(
        "--auto-poses needs the target (--target ...) and the intrinsics (--intrinsics) to see "
        "the board");
  auto d = targets::TargetDetector::create(*r.target);
  if (!d) return d.status();
  r.detector = std::move(*d);
  return Status::ok();
}

}  // namespace

Status setUpAcquisition(const AcquireArgs& a, AcquireRun& r) {
  if (Status st = checkArgs(a); !st) return st;
  r.sim = a.camera == "sim";
  r.frameTimeoutS = a.frameTimeout;
  for (auto step : {parseInputs, openSession, r.sim ? openSimulatedCell : openDevices, configure})
    if (Status st = step(a, r); !st) return st;
  return Status::ok();
}

}  // namespace hew::cli
