// `handeye-workbench acquire SESSION --camera URI --robot URI [--count N] [--auto-poses] ...`:
// records samples headless into a core session (SESSION.json + images/), creating it or
// extending it. With the simulated cell (--camera sim --robot sim --auto-poses) the robot
// visits the guided mode's next-pose suggestions: the first moves use a nominal mount guess
// (the camera along the flange), from the third sample on the hand-eye estimate of
// core/handeye; the hidden truth is never used, only written to ground_truth.json next to the
// session for checking. With a real robot the suggestions are printed and the technician
// moves the robot (the workbench never commands it), then presses Enter.
#include "acquisition/CameraSource.h"
#include "acquisition/ManualRobot.h"
#include "acquisition/NextPoseAdvisor.h"
#include "acquisition/RobotPoseSource.h"
#include "acquisition/SampleRecorder.h"
#include "acquisition/SimulatedCell.h"
#include "camera/IntrinsicsIo.h"
#include "camera/TargetPose.h"
#include "cli/Command.h"
#include "cli/TargetArgs.h"
#include "geometry/Rotation.h"
#include "handeye/HandEye.h"
#include "session/PoseCsv.h"
#include "session/SessionJson.h"
#include "targets/TargetDetector.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

namespace hew::cli {

namespace {

namespace fs = std::filesystem;
using acquisition::SimulatedCell;

struct AcquireArgs {
  std::string session, camera, robot, setup, intrinsics;
  TargetArgs target;
  int count = -1;  // -1: 15 with the simulated cell, until stopped otherwise
  bool autoPoses = false, listCameras = false;
  unsigned simSeed = 1;
  double imageNoisePx = 0.3, robotNoiseMm = 0.1, robotNoiseDeg = 0.01;
  double minTiltDeg = 20.0, maxTiltDeg = 45.0, maxMoveDeg = 90.0;
  double maxMotionDeg = 0.05, maxMotionMm = 0.2, frameTimeout = 2.0, interval = -1;
  std::string preset, robotDirection, units, rotation;
  double exposureUs = 0, gain = std::nan("");
  std::string pixelFormat, region;
};

std::string sessionFile(const std::string& arg) {
  if (fs::path(arg).extension() == ".json") return arg;
  return (fs::path(arg) / "session.json").string();
}

// The advisor's view of one recorded sample: detection and camera_from_target.
std::optional<handeye::PoseSample> viewOf(const acquisition::RecordedSample& r,
                                          const targets::TargetDetector& detector,
                                          const camera::CameraIntrinsics& k) {
  const targets::TargetDetection d = detector.detect(r.image);
  if (!d.found) return std::nullopt;
  auto pose = camera::estimateTargetPose(d, k);
  if (!pose) return std::nullopt;
  return handeye::PoseSample{r.sample.id, r.sample.baseFromGripper, pose->cameraFromTarget};
}

std::optional<geometry::Rigid3> estimateHandEye(const std::vector<handeye::PoseSample>& views) {
  if (views.size() < 3) return std::nullopt;
  handeye::HandEyeOptions o;
  o.methods = {handeye::Method::TsaiLenz, handeye::Method::Nonlinear};
  o.computeUncertainty = false;
  auto rep = handeye::solveHandEye(views, o);
  if (!rep || rep->selected < 0) return std::nullopt;
  return rep->results[static_cast<size_t>(rep->selected)]
      .handEye;  // eye-in-hand (o.setup): gripper_from_camera
}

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

std::string describeMove(const geometry::Rigid3& from, const geometry::Rigid3& to) {
  const geometry::Rigid3 d = from.inverse() * to;
  char b[96];
  std::snprintf(b, sizeof b, "%.1f deg, %.0f mm",
                geometry::rotationAngle(d.rotation()) * 180 / M_PI, d.translation().norm() * 1e3);
  return b;
}

int runAcquire(const AcquireArgs& a) {
  if (a.listCameras) {
    for (const auto& d : acquisition::listCameras(false))
      std::cout << d.uri << "  " << d.description << "\n";
    std::cout << "sim  the simulated cell (with --robot sim)\n";
    return 0;
  }
  if (a.session.empty() || a.camera.empty() || a.robot.empty()) {
    std::cerr << "error: acquire needs SESSION, --camera and --robot (or --list-cameras)\n";
    return 2;
  }
  const bool sim = a.camera == "sim";
  if (sim != (a.robot == "sim")) {
    std::cerr << "error: the simulated cell gives both: use --camera sim with --robot sim\n";
    return 2;
  }
  if (sim && !a.autoPoses) {
    std::cerr << "error: nobody jogs the simulated robot here: add --auto-poses (or use the GUI's "
                 "live view)\n";
    return 2;
  }
  if (a.count == 0 || a.count < -1 || a.count > 500) {
    std::cerr << "error: --count must be 1..500\n";
    return 2;
  }
  auto format = robotFormat(a);
  if (!format) {
    std::cerr << "error: " << format.status().message() << "\n";
    return 2;
  }
  auto settings = cameraSettings(a);
  if (!settings) {
    std::cerr << "error: " << settings.status().message() << "\n";
    return 2;
  }
  handeye::Setup setup = handeye::Setup::EyeInHand;
  if (!a.setup.empty() && !handeye::parseSetup(a.setup, &setup)) {
    std::cerr << "error: --setup must be eye-in-hand or eye-to-hand\n";
    return 2;
  }
  std::optional<targets::TargetSpec> target;
  if (a.target.given()) {
    auto t = a.target.spec();
    if (!t) {
      std::cerr << "error: " << t.status().message() << "\n";
      return 2;
    }
    target = *t;
  }
  std::optional<camera::CameraIntrinsics> intrinsics;
  if (!a.intrinsics.empty()) {
    std::error_code ec;
    auto k = fs::exists(a.intrinsics, ec) ? camera::loadIntrinsics(a.intrinsics)
                                          : camera::intrinsicsFromList(a.intrinsics);
    if (!k) {
      std::cerr << "error: --intrinsics: " << k.status().message() << "\n";
      return 2;
    }
    intrinsics = *k;
  }

  // The session: extend it when it exists, else create it.
  const std::string path = sessionFile(a.session);
  const fs::path dir = fs::absolute(fs::path(path)).parent_path();
  session::Session s;
  std::error_code ec;
  const bool existed = fs::exists(path, ec);
  if (existed) {
    auto loaded = session::loadSession(path);
    if (!loaded) {
      std::cerr << "error: " << loaded.status().message() << "\n";
      return 2;
    }
    s = std::move(*loaded);
    if (!a.setup.empty() && s.setup != setup) {
      std::cerr << "error: " << path << " is a " << handeye::setupName(s.setup) << " session, not "
                << a.setup << "\n";
      return 2;
    }
    setup = s.setup;
    if (target && s.target && session::targetToJson(*target) != session::targetToJson(*s.target)) {
      std::cerr << "error: " << path << " was recorded with another target ("
                << s.target->describe() << ")\n";
      return 2;
    }
    if (!target && s.target) target = s.target;
  } else {
    fs::create_directories(dir, ec);
    if (ec) {
      std::cerr << "error: cannot create " << dir.string() << ": " << ec.message() << "\n";
      return 2;
    }
    s.setup = setup;
  }

  // Sources.
  std::unique_ptr<SimulatedCell> cell;
  std::unique_ptr<acquisition::CameraSource> ownCamera;
  std::unique_ptr<acquisition::RobotPoseSource> ownRobot;
  nlohmann::json truth;
  const fs::path truthPath = dir / "ground_truth.json";
  if (sim) {
    if (setup != handeye::Setup::EyeInHand) {
      std::cerr << "error: --auto-poses moves the camera about the board: the simulated cell "
                   "supports eye-in-hand here\n";
      return 2;
    }
    acquisition::SimulatedCellOptions o = acquisition::defaultSimulatedCell(setup);
    if (target) o.target = *target;
    if (intrinsics) o.camera = *intrinsics;
    if (o.camera.width <= 0 || o.camera.height <= 0) {
      o.camera.width = 640;
      o.camera.height = 480;
    }
    o.seed = a.simSeed;
    o.imageNoisePx = a.imageNoisePx;
    o.robotNoiseM = a.robotNoiseMm * 1e-3;
    o.robotNoiseDeg = a.robotNoiseDeg;
    auto c = SimulatedCell::create(o);
    if (!c) {
      std::cerr << "error: " << c.status().message() << "\n";
      return 2;
    }
    cell = std::move(*c);
    truth = cell->groundTruth();
    truth["samples"] = nlohmann::json::array();
    if (existed && fs::exists(truthPath, ec)) {
      std::ifstream f(truthPath);
      nlohmann::json old = nlohmann::json::parse(f, nullptr, false);
      nlohmann::json oldCell = old.is_discarded() ? nlohmann::json() : old;
      if (oldCell.is_object()) oldCell.erase("samples");
      nlohmann::json newCell = truth;
      newCell.erase("samples");
      if (oldCell != newCell) {
        std::cerr << "error: " << truthPath.string()
                  << " belongs to another simulated cell: extend it with the same options\n";
        return 2;
      }
      if (old.contains("samples")) truth["samples"] = old["samples"];
    }
    if (!target) target = o.target;
    if (!s.target) s.target = o.target;
    if (!s.camera) s.camera = session::CameraInfo{o.camera, "ground-truth", 0.0};
    if (!s.notes.is_object()) s.notes = nlohmann::json::object();
    s.notes["ground_truth"] = "ground_truth.json";
    s.notes["generator"] = "handeye-workbench acquire (simulated cell)";
  } else {
    auto c = acquisition::openCamera(a.camera);
    if (!c) {
      std::cerr << "error: " << c.status().message() << "\n";
      return 2;
    }
    ownCamera = std::move(*c);
    auto r = acquisition::openRobot(a.robot, *format);
    if (!r) {
      std::cerr << "error: " << r.status().message() << "\n";
      return 2;
    }
    ownRobot = std::move(*r);
    if (!s.target && target) s.target = target;
    if (intrinsics) s.camera = session::CameraInfo{*intrinsics, "given", 0.0};
    if (!s.notes.is_object()) s.notes = nlohmann::json::object();
    s.notes["acquired_with"] = {
        {"camera", a.camera}, {"robot", a.robot}, {"camera_description", ownCamera->description()}};
  }
  acquisition::CameraSource& cameraSource = sim ? cell->camera() : *ownCamera;
  acquisition::RobotPoseSource& robot = sim ? cell->robot() : *ownRobot;
  auto* manual = dynamic_cast<acquisition::ManualRobot*>(&robot);
  if (settings->exposureUs || settings->gain || !settings->pixelFormat.empty() ||
      settings->region) {
    if (Status st = cameraSource.configure(*settings); !st) {
      std::cerr << "error: camera settings: " << st.message() << "\n";
      return 2;
    }
  }
  std::cerr << "camera: " << cameraSource.description() << "\nrobot: " << robot.status() << "\n";

  // Detection for the advisor (needs the target and intrinsics).
  std::unique_ptr<targets::TargetDetector> detector;
  if (a.autoPoses) {
    if (!target || !s.camera) {
      std::cerr << "error: --auto-poses needs the target (--target ...) and the intrinsics "
                   "(--intrinsics) to see the board\n";
      return 2;
    }
    auto d = targets::TargetDetector::create(*target);
    if (!d) {
      std::cerr << "error: " << d.status().message() << "\n";
      return 2;
    }
    detector = std::move(*d);
  }
  const camera::CameraIntrinsics k = s.camera ? s.camera->intrinsics : camera::CameraIntrinsics{};

  acquisition::RecorderOptions ro;
  ro.maxMotionDeg = a.maxMotionDeg;
  ro.maxMotionMm = a.maxMotionMm;
  ro.frameTimeoutS = a.frameTimeout;
  std::string why;
  if (!ro.check(&why)) {
    std::cerr << "error: " << why << "\n";
    return 2;
  }
  const int count = a.count > 0 ? a.count : sim ? 15 : 100000;
  // Nominal mount guess (eye-in-hand): the camera looks along the flange's z, 5 cm ahead.
  const geometry::Rigid3 nominalGripperFromCamera(Eigen::Matrix3d::Identity(),
                                                  Eigen::Vector3d(0, 0, 0.05));
  // The advisor keeps these in the image: the target's points and the outline a detector
  // needs (the outer squares of a chessboard).
  std::vector<Eigen::Vector3d> printPoints;
  if (detector) {
    const auto& l = detector->layout();
    printPoints = l.points;
    for (const Eigen::Vector2d& c : acquisition::detectableCorners(l))
      printPoints.emplace_back(c.x(), c.y(), 0.0);
  }
  std::vector<handeye::PoseSample> views;
  int taken = 0, failures = 0, sim_retakes = 0;
  bool interrupted = false;
  if (sim) {
    if (Status st = cell->moveTo(cell->homePose()); !st) {
      std::cerr << "error: " << st.message() << "\n";
      return 1;
    }
  }
  while (taken < count) {
    // 1. Get the robot where the next sample should be.
    if (sim && !views.empty()) {
      const std::optional<geometry::Rigid3> estimate = estimateHandEye(views);
      acquisition::AdvisorInput in;
      in.samples = views;
      in.camera = k;
      in.boardPoints = printPoints;
      in.gripperFromCamera = estimate ? *estimate : nominalGripperFromCamera;
      in.limits.maxTiltDeg = a.maxTiltDeg;
      in.limits.orbitFromAnySample = estimate.has_value();
      bool moved = false;
      std::string last;
      // Largest moves first; when no move keeps the tilt inside its range (the nominal mount
      // guess can land far from the intended view), drop the lower tilt bound.
      const std::pair<double, double> attempts[] = {{estimate ? a.maxMoveDeg : 20.0, a.minTiltDeg},
                                                    {25.0, a.minTiltDeg},
                                                    {15.0, a.minTiltDeg},
                                                    {40.0, 0.0},
                                                    {20.0, 0.0},
                                                    {8.0, 0.0}};
      for (const auto& [maxMove, minTilt] : attempts) {
        in.limits.maxMoveDeg = maxMove;
        in.limits.minTiltDeg = minTilt;
        // Once X is estimated, spread the views (not within 10° of one taken) while the
        // tilt bound holds; the fallbacks drop both.
        in.limits.minViewSeparationDeg = estimate && minTilt > 0 ? 10.0 : 0.0;
        const acquisition::CoverageReport report = acquisition::adviseNextPose(in);
        if (!report.next.found || !report.next.baseFromGripper) {
          last = report.next.message;
          continue;
        }
        const geometry::Rigid3 from = views.back().baseFromGripper;
        if (Status st = cell->moveTo(*report.next.baseFromGripper); !st) {
          last = st.message();
          continue;
        }
        // Look before taking, as a technician watching the live view would: when the board
        // is not found from there, go back and try a smaller move.
        auto preview = cameraSource.grab(a.frameTimeout);
        if (!preview || !detector->detect(preview->image).found) {
          last = preview ? "the board was not found from the suggested pose"
                         : preview.status().message();
          (void)cell->moveTo(from);
          continue;
        }
        std::fprintf(stderr,
                     "move %d: %s, orbit %.0f deg about (%.2f, %.2f, %.2f) in the camera, axis "
                     "sigma_min %.3f -> %.3f (X: %s)\n",
                     taken + 1, describeMove(from, *report.next.baseFromGripper).c_str(),
                     report.next.angleDeg, report.next.axisInCamera.x(),
                     report.next.axisInCamera.y(), report.next.axisInCamera.z(),
                     report.singularValues.minCoeff(), report.next.predictedSigmaMin,
                     estimate ? "estimate" : "nominal mount");
        moved = true;
        break;
      }
      if (!moved) {
        std::cerr << "error: no suggested pose could be reached: " << last << "\n";
        break;
      }
    } else if (!sim) {
      if (a.autoPoses && !views.empty() && detector) {
        acquisition::AdvisorInput in;
        in.samples = views;
        in.camera = k;
        in.boardPoints = printPoints;
        if (setup == handeye::Setup::EyeInHand) in.gripperFromCamera = estimateHandEye(views);
        std::cerr << acquisition::adviseNextPose(in).next.message << "\n";
      }
      if (manual) {
        std::cerr << "sample " << taken + 1 << ": paste the robot pose ("
                  << format->expectedColumns()
                  << " without the id, or 16 numbers of a 4x4), empty line to stop:\n";
        std::string line;
        if (!std::getline(std::cin, line) || line.empty()) {
          interrupted = true;
          break;
        }
        if (Status st = manual->setPoseText(line); !st) {
          std::cerr << "error: " << st.message() << "\n";
          continue;
        }
      } else if (a.interval >= 0) {
        std::this_thread::sleep_for(std::chrono::duration<double>(a.interval));
      } else {
        std::cerr << "sample " << taken + 1
                  << ": move the robot, let it settle, press Enter (q to stop)\n";
        std::string line;
        if (!std::getline(std::cin, line) || line == "q") {
          interrupted = true;
          break;
        }
      }
    }
    // 2. Take it.
    auto r = acquisition::takeSample(s, path, cameraSource, robot, ro);
    if (!r) {
      std::cerr << "error: " << r.status().message() << "\n";
      ++failures;
      if (!cameraSource.connected() || !robot.connected()) {
        std::cerr << "reconnecting...\n";
        if (!cameraSource.connected()) (void)cameraSource.reconnect();
        if (!robot.connected()) (void)robot.reconnect();
      }
      if (failures >= 5) break;
      continue;
    }
    failures = 0;
    ++taken;
    if (sim) {
      truth["samples"].push_back(cell->truthSample(r->sample.id));
      if (Status st = session::writeFileAtomically(truthPath.string(), truth.dump(1) + "\n"); !st) {
        std::cerr << "error: " << st.message() << "\n";
        return 1;
      }
    }
    std::optional<handeye::PoseSample> v;
    if (detector && s.camera) v = viewOf(*r, *detector, k);
    if (v) views.push_back(*v);
    if (sim && !v && sim_retakes < 5) {
      // The frame of the sample was worse than the preview (image noise): take it again.
      ++sim_retakes;
      s.samples.pop_back();
      fs::remove(r->imagePath, ec);
      truth["samples"].erase(truth["samples"].size() - 1);
      if (Status st = session::saveSession(path, s); !st) {
        std::cerr << "error: " << st.message() << "\n";
        return 1;
      }
      --taken;
      std::fprintf(stderr, "sample %s: board not found in the frame, taken again\n",
                   r->sample.id.c_str());
      continue;
    }
    const auto rpy = geometry::rollPitchYawFromRotation(r->sample.baseFromGripper.rotation());
    std::fprintf(stderr,
                 "sample %s: %s, base_from_gripper at (%.1f, %.1f, %.1f) mm, roll/pitch/yaw (%.2f, "
                 "%.2f, %.2f) deg (frame %.0f ms "
                 "after the pose, robot still within %.3f deg / %.3f mm)%s\n",
                 r->sample.id.c_str(), r->sample.image.c_str(),
                 1e3 * r->sample.baseFromGripper.translation().x(),
                 1e3 * r->sample.baseFromGripper.translation().y(),
                 1e3 * r->sample.baseFromGripper.translation().z(), rpy.roll * 180 / M_PI,
                 rpy.pitch * 180 / M_PI, rpy.yaw * 180 / M_PI,
                 (r->frameStampS - r->poseStampS) * 1e3, r->motionDeg, r->motionMm,
                 detector && !v ? " - target not found in this view" : "");
    if (sim && !v) {
      std::cerr << "error: the simulated camera lost the board; stopping\n";
      break;
    }
  }
  std::cout << "recorded " << taken << " sample(s) into " << path << " (" << s.samples.size()
            << " in the session)";
  if (sim) std::cout << ", truth in " << truthPath.string();
  std::cout << "\nnext: handeye-workbench calibrate " << path << "\n";
  if (interrupted || a.count < 0) return taken > 0 || interrupted ? 0 : 1;
  return taken == count ? 0 : 1;
}

}  // namespace

void registerAcquireCommand(CLI::App& app, CommandContext& context) {
  auto a = std::make_shared<AcquireArgs>();
  CLI::App* cmd = app.add_subcommand(
      "acquire", "Record samples live: camera frames with the robot pose of that instant");
  cmd->add_option(
      "session", a->session,
      "session file (.json) or folder (its session.json); created when absent, else extended");
  cmd->add_option(
      "--camera", a->camera,
      "aravis:ID (aravis: = first, aravis:Fake_1), v4l2:/dev/videoN, folder:DIR or sim");
  cmd->add_option("--robot", a->robot,
                  "tcp://HOST:PORT (resources/robot-server), manual (paste poses on stdin) or sim");
  cmd->add_option("--count", a->count,
                  "samples to take (default: 15 with sim, until stopped otherwise)");
  cmd->add_flag("--auto-poses", a->autoPoses,
                "visit the guided mode's next-pose suggestions (sim), or print them before each "
                "sample (real robot)");
  cmd->add_flag("--list-cameras", a->listCameras,
                "list the GenICam and V4L2 cameras found and exit");
  cmd->add_option("--setup", a->setup, "eye-in-hand (default) or eye-to-hand (new sessions)");
  addTargetOptions(cmd, a->target, false);
  cmd->add_option("--intrinsics", a->intrinsics,
                  "intrinsics file, or fx,fy,cx,cy[,k1,k2,p1,p2,k3] (sim: the simulated camera)");
  cmd->add_option("--sim-seed", a->simSeed, "simulated cell: random seed")->capture_default_str();
  cmd->add_option("--image-noise-px", a->imageNoisePx, "simulated cell: corner noise sigma (px)")
      ->capture_default_str();
  cmd->add_option("--robot-noise-mm", a->robotNoiseMm,
                  "simulated cell: repeatability, translation sigma per axis (mm)")
      ->capture_default_str();
  cmd->add_option("--robot-noise-deg", a->robotNoiseDeg,
                  "simulated cell: repeatability, rotation sigma per axis (deg)")
      ->capture_default_str();
  cmd->add_option("--min-tilt-deg", a->minTiltDeg,
                  "--auto-poses: smallest angle between the optical axis and the board normal")
      ->capture_default_str();
  cmd->add_option("--max-tilt-deg", a->maxTiltDeg,
                  "--auto-poses: largest angle between the optical axis and the board normal")
      ->capture_default_str();
  cmd->add_option("--max-move-deg", a->maxMoveDeg,
                  "--auto-poses: largest rotation of one suggested move once X is estimated")
      ->capture_default_str();
  cmd->add_option("--max-motion-deg", a->maxMotionDeg,
                  "refuse a sample when the robot turned more between the pose reads")
      ->capture_default_str();
  cmd->add_option("--max-motion-mm", a->maxMotionMm,
                  "refuse a sample when the robot moved more between the pose reads")
      ->capture_default_str();
  cmd->add_option("--frame-timeout", a->frameTimeout, "seconds to wait for a frame")
      ->capture_default_str();
  cmd->add_option("--interval", a->interval,
                  "take a sample every S seconds instead of waiting for Enter");
  cmd->add_option("--preset", a->preset,
                  "robot pose convention preset: ur, kuka, fanuc, abb, franka");
  cmd->add_option("--robot-direction", a->robotDirection,
                  "base_from_gripper (default) or gripper_from_base");
  cmd->add_option("--units", a->units, "robot translation unit: m (default) or mm");
  cmd->add_option("--rotation", a->rotation, "robot rotation format (as in solve --rotation)");
  cmd->add_option("--exposure-us", a->exposureUs, "camera exposure time (us)");
  cmd->add_option("--gain", a->gain, "camera gain (GenICam: dB)");
  cmd->add_option("--pixel-format", a->pixelFormat,
                  "camera pixel format (GenICam name: Mono8, BayerRG8, ...; V4L2 FOURCC)");
  cmd->add_option("--region", a->region, "sensor region x,y,width,height (pixels)");
  cmd->callback([a, &context] { context.exitCode = runAcquire(*a); });
}

}  // namespace hew::cli
