// `handeye-workbench acquire SESSION --camera URI --robot URI [--count N] [--auto-poses] ...`:
// records samples headless into a core session (SESSION.json + images/), creating it or
// extending it. The guided policy is core/jobs/GuidedAcquisition, the same as the GUI's:
// with the simulated cell (--camera sim --robot sim --auto-poses) the robot visits its
// proposals, backing off down its ladder when a pose is refused or the preview misses the
// board (the first moves use a nominal mount guess, from the third sample on a hand-eye
// estimate); the hidden truth is never used, only written to ground_truth.json next to the
// session for checking. With a real robot the proposals are printed and the technician moves
// the robot (the workbench never commands it), then presses Enter. With --auto-poses each
// new sample is detected and posed at once (the policy's view of it). `--suggest FILE`
// writes the proposal and the retakes for the session as it is, and records nothing.
#include "acquisition/CameraSource.h"
#include "acquisition/ManualRobot.h"
#include "acquisition/RobotPoseSource.h"
#include "acquisition/SampleRecorder.h"
#include "acquisition/SimulatedCell.h"
#include "camera/IntrinsicsIo.h"
#include "cli/Command.h"
#include "cli/JsonOutput.h"
#include "cli/TargetArgs.h"
#include "geometry/Rotation.h"
#include "geometry/Units.h"
#include "jobs/Calibration.h"
#include "jobs/GuidedAcquisition.h"
#include "jobs/SimulatedCellLink.h"
#include "session/PoseCsv.h"
#include "session/SessionJson.h"
#include "session/SessionPipeline.h"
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
using geometry::kDegPerRad;
const acquisition::AdvisorLimits kPolicyLimits = jobs::GuidedAcquisitionOptions{}.limits;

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

std::string sessionFile(const std::string& arg) {
  if (fs::path(arg).extension() == ".json") return arg;
  return (fs::path(arg) / "session.json").string();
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

// Everything a run works with: the session, its sources and the detector.
struct Run {
  std::string path;  // the session file
  fs::path dir, truthPath;
  bool existed = false, sim = false;
  double frameTimeoutS = 2.0;
  session::Session s;
  handeye::Setup setup = handeye::Setup::EyeInHand;
  std::optional<targets::TargetSpec> target;
  std::optional<camera::CameraIntrinsics> intrinsics;
  session::RobotPoseFormat format;
  acquisition::CameraSettings settings;
  std::unique_ptr<SimulatedCell> cell;
  std::unique_ptr<acquisition::CameraSource> ownCamera;
  std::unique_ptr<acquisition::RobotPoseSource> ownRobot;
  std::unique_ptr<targets::TargetDetector> detector;  // with --auto-poses
  nlohmann::json truth;                               // the simulated cell's
  acquisition::CameraSource* camera = nullptr;
  acquisition::RobotPoseSource* robot = nullptr;
};

// Prints the error; input and set-up errors exit 2.
int fail(const Status& st, int code = 2) {
  std::cerr << "error: " << st.message() << "\n";
  return code;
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

Status parseInputs(const AcquireArgs& a, Run& r) {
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
Status openSession(const AcquireArgs& a, Run& r) {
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
Status continueTruth(Run& r) {
  r.truth = r.cell->groundTruth();
  r.truth["samples"] = nlohmann::json::array();
  std::error_code ec;
  if (!r.existed || !fs::exists(r.truthPath, ec)) return Status::ok();
  std::ifstream f(r.truthPath);
  nlohmann::json old = nlohmann::json::parse(f, nullptr, false);
  nlohmann::json oldCell = old.is_discarded() ? nlohmann::json() : old;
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

Status openSimulatedCell(const AcquireArgs& a, Run& r) {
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

Status openDevices(const AcquireArgs& a, Run& r) {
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
Status configure(const AcquireArgs& a, Run& r) {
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

jobs::GuidedAcquisitionOptions guidedOptions(const AcquireArgs& a) {
  jobs::GuidedAcquisitionOptions o;
  o.limits.minTiltDeg = a.minTiltDeg;
  o.limits.maxTiltDeg = a.maxTiltDeg;
  o.limits.maxMoveDeg = a.maxMoveDeg;
  return o;
}

// Detection and camera_from_target of the new sample (the guided policy's view of it).
Status prepareAndSave(Run& r) {
  NullProgress progress;
  session::PipelineReport report;
  if (Status st =
          jobs::prepareSession(r.s, r.path, session::PipelineOptions{}, report, progress, {});
      !st)
    return st;
  return session::saveSession(r.path, r.s);
}

// Sends the simulated arm to the policy's next pose (backing off down its ladder).
Status moveToNextPose(Run& r, const jobs::GuidedAcquisition& policy, int move) {
  const jobs::GuidedInput in = jobs::guidedInput(r.s);
  auto from = r.robot->currentPose();
  if (!from) return from.status();
  jobs::SimulatedCellLink link(*r.cell, *r.detector, r.frameTimeoutS);
  auto visit = policy.visit(in, policy.propose(in), link, from->baseFromGripper, StopToken{});
  if (!visit) return visit.status();
  const jobs::Proposal& p = visit->reached;
  std::fprintf(stderr,
               "move %d: %s, orbit %.0f deg about (%.2f, %.2f, %.2f) in the camera, axis "
               "sigma_min %.3f -> %.3f (X: %s, rung %zu)\n",
               move, describeMove(from->baseFromGripper, *p.next().baseFromGripper).c_str(),
               p.next().angleDeg, p.next().axisInCamera.x(), p.next().axisInCamera.y(),
               p.next().axisInCamera.z(), p.coverage.singularValues.minCoeff(),
               p.next().predictedSigmaMin, jobs::mountSourceName(p.mount), p.rung);
  return Status::ok();
}

enum class Wait { Take, Skip, Stop };

// A real robot: the technician moves it (after the policy's suggestion), then says so.
Wait waitForTechnician(const AcquireArgs& a, Run& r, const jobs::GuidedAcquisition& policy,
                       int taken) {
  if (a.autoPoses) {
    const jobs::GuidedInput in = jobs::guidedInput(r.s);
    if (!in.views.empty()) std::cerr << policy.propose(in).next().message << "\n";
  }
  std::string line;
  if (auto* manual = dynamic_cast<acquisition::ManualRobot*>(r.robot)) {
    std::cerr << "sample " << taken + 1 << ": paste the robot pose (" << r.format.expectedColumns()
              << " without the id, or 16 numbers of a 4x4), empty line to stop:\n";
    if (!std::getline(std::cin, line) || line.empty()) return Wait::Stop;
    if (Status st = manual->setPoseText(line); !st) {
      std::cerr << "error: " << st.message() << "\n";
      return Wait::Skip;
    }
  } else if (a.interval >= 0) {
    std::this_thread::sleep_for(std::chrono::duration<double>(a.interval));
  } else {
    std::cerr << "sample " << taken + 1
              << ": move the robot, let it settle, press Enter (q to stop)\n";
    if (!std::getline(std::cin, line) || line == "q") return Wait::Stop;
  }
  return Wait::Take;
}

void printSample(const acquisition::RecordedSample& rec, bool targetMissed) {
  const auto& t = rec.sample.baseFromGripper;
  const auto rpy = geometry::rollPitchYawFromRotation(t.rotation());
  std::fprintf(stderr,
               "sample %s: %s, base_from_gripper at (%.1f, %.1f, %.1f) mm, roll/pitch/yaw (%.2f, "
               "%.2f, %.2f) deg (frame %.0f ms after the pose, robot still within %.3f deg / "
               "%.3f mm)%s\n",
               rec.sample.id.c_str(), rec.sample.image.c_str(), 1e3 * t.translation().x(),
               1e3 * t.translation().y(), 1e3 * t.translation().z(), rpy.roll * kDegPerRad,
               rpy.pitch * kDegPerRad, rpy.yaw * kDegPerRad,
               (rec.frameStampS - rec.poseStampS) * 1e3, rec.motionDeg, rec.motionMm,
               targetMissed ? " - target not found in this view" : "");
}

// Drops the sample just recorded (its frame missed the target) from the session and disk.
Status dropLastSample(Run& r, const acquisition::RecordedSample& rec) {
  std::error_code ec;
  r.s.samples.pop_back();
  fs::remove(rec.imagePath, ec);
  r.truth["samples"].erase(r.truth["samples"].size() - 1);
  return session::saveSession(r.path, r.s);
}

// What became of one recorded sample.
enum class Recorded { Kept, TakeAgain, Lost };

Expected<Recorded> afterRecording(Run& r, const acquisition::RecordedSample& rec,
                                  const jobs::GuidedAcquisition& policy, int& frameRetakes) {
  if (r.sim) {
    r.truth["samples"].push_back(r.cell->truthSample(rec.sample.id));
    if (Status st = session::writeFileAtomically(r.truthPath.string(), r.truth.dump(1) + "\n"); !st)
      return st;
  }
  bool missed = false;
  if (r.detector) {
    if (Status st = prepareAndSave(r); !st) return st;
    const session::Sample* smp = r.s.find(rec.sample.id);
    missed = smp == nullptr || smp->state != session::SampleState::Detected || !smp->pose;
  }
  if (r.sim && missed && policy.retakeFrame(frameRetakes)) {
    // The frame of the sample was worse than the preview (image noise): take it again.
    ++frameRetakes;
    if (Status st = dropLastSample(r, rec); !st) return st;
    std::fprintf(stderr, "sample %s: board not found in the frame, taken again\n",
                 rec.sample.id.c_str());
    return Recorded::TakeAgain;
  }
  printSample(rec, missed);
  if (r.sim && missed) {
    std::cerr << "error: the simulated camera lost the board; stopping\n";
    return Recorded::Lost;
  }
  return Recorded::Kept;
}

struct Tally {
  int taken = 0;
  bool interrupted = false;
};

// Records up to `count` samples; a failure of the run itself (a file) is an error.
Expected<Tally> recordSamples(const AcquireArgs& a, Run& r, const acquisition::RecorderOptions& ro,
                              const jobs::GuidedAcquisition& policy, int count) {
  Tally t;
  int failures = 0, frameRetakes = 0;
  while (t.taken < count) {
    // 1. Get the robot where the next sample should be.
    if (r.sim && !session::poseSamples(r.s).empty()) {
      if (Status st = moveToNextPose(r, policy, t.taken + 1); !st) {
        std::cerr << "error: " << st.message() << "\n";
        break;
      }
    } else if (!r.sim) {
      const Wait w = waitForTechnician(a, r, policy, t.taken);
      if (w == Wait::Stop) {
        t.interrupted = true;
        break;
      }
      if (w == Wait::Skip) continue;
    }
    // 2. Take it.
    auto rec = acquisition::takeSample(r.s, r.path, *r.camera, *r.robot, ro);
    if (!rec) {
      std::cerr << "error: " << rec.status().message() << "\n";
      if (!r.camera->connected() || !r.robot->connected()) {
        std::cerr << "reconnecting...\n";
        if (!r.camera->connected()) (void)r.camera->reconnect();
        if (!r.robot->connected()) (void)r.robot->reconnect();
      }
      if (++failures >= 5) break;
      continue;
    }
    failures = 0;
    auto what = afterRecording(r, *rec, policy, frameRetakes);
    if (!what) return what.status();
    if (*what == Recorded::TakeAgain) continue;
    ++t.taken;
    if (*what == Recorded::Lost) break;
  }
  return t;
}

// `acquire SESSION --suggest FILE`: the policy's next pose and retakes for the session as
// it is, nothing recorded.
int runSuggest(const AcquireArgs& a, const jobs::GuidedAcquisition& policy) {
  auto s = session::loadSession(sessionFile(a.session));
  if (!s) return fail(s.status());
  const jobs::Proposal p = policy.propose(jobs::guidedInput(*s));
  std::cout << p.next().message << "\n";
  for (const jobs::Retake& x : p.retakes)
    std::cout << "take again: " << x.id << " (" << x.reason << ")\n";
  if (!writeJsonOutput(a.suggest, jobs::proposalToJson(p))) return 2;
  return p.found() ? 0 : 1;
}

int runAcquire(const AcquireArgs& a) {
  if (a.listCameras) {
    for (const auto& d : acquisition::listCameras(false))
      std::cout << d.uri << "  " << d.description << "\n";
    std::cout << "sim  the simulated cell (with --robot sim)\n";
    return 0;
  }
  const jobs::GuidedAcquisition policy(guidedOptions(a));
  if (std::string why; !policy.check(&why)) return fail(Status::invalidInput(why));
  if (!a.suggest.empty()) {
    if (a.session.empty()) return fail(Status::invalidInput("--suggest needs SESSION"));
    return runSuggest(a, policy);
  }
  if (Status st = checkArgs(a); !st) return fail(st);
  Run r;
  r.sim = a.camera == "sim";
  r.frameTimeoutS = a.frameTimeout;
  for (auto step : {parseInputs, openSession})
    if (Status st = step(a, r); !st) return fail(st);
  if (Status st = r.sim ? openSimulatedCell(a, r) : openDevices(a, r); !st) return fail(st);
  if (Status st = configure(a, r); !st) return fail(st);
  acquisition::RecorderOptions ro;
  ro.maxMotionDeg = a.maxMotionDeg;
  ro.maxMotionMm = a.maxMotionMm;
  ro.frameTimeoutS = a.frameTimeout;
  if (std::string why; !ro.check(&why)) return fail(Status::invalidInput(why));
  const int count = a.count > 0 ? a.count : r.sim ? 15 : 100000;
  for (const jobs::Retake& x : jobs::retakesOf(r.s))
    std::cerr << "the assessment asks to take again: " << x.id << " (" << x.reason << ")\n";
  if (r.sim) {
    if (Status st = r.cell->moveTo(r.cell->homePose()); !st) return fail(st, 1);
  }
  if (r.detector && jobs::needsPreparation(r.s)) {
    if (Status st = prepareAndSave(r); !st) return fail(st, 1);
  }
  auto t = recordSamples(a, r, ro, policy, count);
  if (!t) return fail(t.status(), 1);
  std::cout << "recorded " << t->taken << " sample(s) into " << r.path << " (" << r.s.samples.size()
            << " in the session)";
  if (r.sim) std::cout << ", truth in " << r.truthPath.string();
  std::cout << "\nnext: handeye-workbench calibrate " << r.path << "\n";
  if (t->interrupted || a.count < 0) return t->taken > 0 || t->interrupted ? 0 : 1;
  return t->taken == count ? 0 : 1;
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
  cmd->add_option("--suggest", a->suggest,
                  "write the guided policy's next pose and retakes for SESSION as it is (JSON) "
                  "and exit, recording nothing (uses the --*-tilt-deg and --max-move-deg limits)");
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
