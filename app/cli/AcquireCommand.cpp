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
// writes the proposal and the retakes for the session as it is, and records nothing. The
// flags and the set-up of the session and sources are in AcquireSetup.{h,cpp}.
#include "acquisition/ManualRobot.h"
#include "acquisition/SampleRecorder.h"
#include "cli/AcquireSetup.h"
#include "cli/Command.h"
#include "cli/JsonOutput.h"
#include "geometry/Rotation.h"
#include "geometry/Units.h"
#include "jobs/Calibration.h"
#include "jobs/GuidedAcquisition.h"
#include "jobs/SimulatedCellLink.h"
#include "session/PoseCsv.h"
#include "session/SessionJson.h"
#include "session/SessionPipeline.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <thread>

namespace hew::cli {

namespace {

namespace fs = std::filesystem;
using geometry::kDegPerRad;

std::string describeMove(const geometry::Rigid3& from, const geometry::Rigid3& to) {
  const geometry::Rigid3 d = from.inverse() * to;
  char b[96];
  std::snprintf(b, sizeof b, "%.1f deg, %.0f mm",
                geometry::rotationAngle(d.rotation()) * 180 / M_PI, d.translation().norm() * 1e3);
  return b;
}

// Prints the error; input and set-up errors exit 2.
int fail(const Status& st, int code = 2) {
  std::cerr << "error: " << st.message() << "\n";
  return code;
}

jobs::GuidedAcquisitionOptions guidedOptions(const AcquireArgs& a) {
  jobs::GuidedAcquisitionOptions o;
  o.limits.minTiltDeg = a.minTiltDeg;
  o.limits.maxTiltDeg = a.maxTiltDeg;
  o.limits.maxMoveDeg = a.maxMoveDeg;
  return o;
}

// Detection and camera_from_target of the new sample (the guided policy's view of it).
Status prepareAndSave(AcquireRun& r) {
  NullProgress progress;
  session::PipelineReport report;
  if (Status st =
          jobs::prepareSession(r.s, r.path, session::PipelineOptions{}, report, progress, {});
      !st)
    return st;
  return session::saveSession(r.path, r.s);
}

// Sends the simulated arm to the policy's next pose (backing off down its ladder).
Status moveToNextPose(AcquireRun& r, const jobs::GuidedAcquisition& policy, int move) {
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
Wait waitForTechnician(const AcquireArgs& a, AcquireRun& r, const jobs::GuidedAcquisition& policy,
                       int taken) {
  if (a.autoPoses) {
    const jobs::GuidedInput in = jobs::guidedInput(r.s);
    if (!in.views.empty()) {
      const jobs::Proposal p = policy.propose(in);
      std::cerr << p.next().message
                << (p.found() && p.mount == jobs::MountSource::Nominal
                        ? " (The robot pose assumes a nominal mount, the camera along the flange, "
                          "until three views give an estimate.)"
                        : "")
                << "\n";
    }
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
Status dropLastSample(AcquireRun& r, const acquisition::RecordedSample& rec) {
  std::error_code ec;
  r.s.samples.pop_back();
  fs::remove(rec.imagePath, ec);
  r.truth["samples"].erase(r.truth["samples"].size() - 1);
  return session::saveSession(r.path, r.s);
}

// What became of one recorded sample.
enum class Recorded { Kept, TakeAgain, Lost };

Expected<Recorded> afterRecording(AcquireRun& r, const acquisition::RecordedSample& rec,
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
Expected<Tally> recordSamples(const AcquireArgs& a, AcquireRun& r,
                              const acquisition::RecorderOptions& ro,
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
    if (!rec->warning.empty())
      std::cerr << "warning: " << rec->sample.id << ": " << rec->warning << "\n";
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
  AcquireRun r;
  if (Status st = setUpAcquisition(a, r); !st) return fail(st);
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
