// `handeye-workbench import visp|csv|moveit|easy-handeye ... -o SESSION`: build a session file.
#include "camera/IntrinsicsIo.h"
#include "cli/Command.h"
#include "cli/TargetArgs.h"
#include "handeye/HandEye.h"
#include "session/EasyHandEye.h"
#include "session/SessionImport.h"
#include "session/SessionJson.h"

#include <iostream>

namespace hew::cli {

namespace {

struct ImportArgs {
  std::string dir, robot, camera, images, moveit, output, setup = "eye-in-hand", intrinsics;
  std::string easySamples, easyCalibration;
  TargetArgs target;
};

int finishImport(Expected<session::Session> s, const ImportArgs& a) {
  if (!s) {
    std::cerr << "error: " << s.status().message() << "\n";
    return 2;
  }
  if (!a.intrinsics.empty()) {
    auto c = camera::loadIntrinsics(a.intrinsics);
    if (!c) {
      std::cerr << "error: " << c.status().message() << "\n";
      return 2;
    }
    s->camera =
        session::CameraInfo{*c, "file:" + session::relativeToSession(a.intrinsics, a.output), 0.0};
  }
  if (Status st = session::saveSession(a.output, *s); !st) {
    std::cerr << "error: " << st.message() << "\n";
    return 2;
  }
  size_t withImage = 0;
  for (const auto& x : s->samples) withImage += !x.image.empty();
  std::cout << "wrote " << a.output << ": " << s->samples.size() << " samples (" << withImage
            << " with images), " << handeye::setupName(s->setup)
            << (s->target ? ", " + s->target->describe() : std::string())
            << (s->camera ? ", camera " + s->camera->intrinsics.describe()
                          : std::string(", no intrinsics yet"))
            << "\n";
  if (session::imagesOutsideAllowed(*s))
    std::cout << "note: the images stay outside the session's folder; the session records that "
                 "you chose them (notes.allow_outside_images)\n";
  for (const auto& x : s->samples)
    if (x.state == session::SampleState::Rejected)
      std::cerr << "warning: sample " << x.id << ": " << x.reason << "\n";
  return 0;
}

bool parseSetupArg(const std::string& s, handeye::Setup* out) {
  if (handeye::parseSetup(s, out)) return true;
  std::cerr << "error: --setup must be eye-in-hand or eye-to-hand, not '" << s << "'\n";
  return false;
}

}  // namespace

void registerImportCommand(CLI::App& app, CommandContext& context) {
  CLI::App* imp = app.add_subcommand(
      "import", "Create a session from a ViSP folder, CSV pose files or MoveIt samples");
  imp->require_subcommand(1);

  auto v = std::make_shared<ImportArgs>();
  CLI::App* visp =
      imp->add_subcommand("visp", "ViSP data folder: *pose_rPe_N.yaml, *image-N.png, camera XML");
  visp->add_option("dir", v->dir, "the folder")->required();
  visp->add_option("--setup", v->setup, "eye-in-hand or eye-to-hand")->capture_default_str();
  addTargetOptions(visp, v->target, true);
  visp->add_option(
      "--intrinsics", v->intrinsics,
      "intrinsics file (OpenCV, ROS camera_info, ViSP XML) instead of the folder's XML");
  visp->add_option("-o,--output", v->output, "session file to write")->required();
  visp->callback([v, &context] {
    handeye::Setup setup;
    if (!parseSetupArg(v->setup, &setup)) {
      context.exitCode = 2;
      return;
    }
    auto spec = v->target.spec();
    if (!spec) {
      std::cerr << "error: " << spec.status().message() << "\n";
      context.exitCode = 2;
      return;
    }
    context.exitCode = finishImport(session::importVispFolder(v->dir, v->output, setup, *spec), *v);
  });

  auto c = std::make_shared<ImportArgs>();
  CLI::App* csv =
      imp->add_subcommand("csv", "CSV pose files of the solve command (id,tx,ty,tz,qx,qy,qz,qw)");
  csv->add_option("--robot-poses", c->robot, "base_from_gripper CSV")->required();
  csv->add_option("--camera-poses", c->camera,
                  "camera_from_target CSV (optional when images are given)");
  csv->add_option("--images", c->images, "folder with images named <id>.png|jpg");
  csv->add_option("--setup", c->setup, "eye-in-hand or eye-to-hand")->capture_default_str();
  addTargetOptions(csv, c->target, false);
  csv->add_option("--intrinsics", c->intrinsics,
                  "intrinsics file (OpenCV, ROS camera_info, ViSP XML)");
  csv->add_option("-o,--output", c->output, "session file to write")->required();
  csv->callback([c, &context] {
    session::CsvImport in;
    if (!parseSetupArg(c->setup, &in.setup)) {
      context.exitCode = 2;
      return;
    }
    if (c->target.given()) {
      auto spec = c->target.spec();
      if (!spec) {
        std::cerr << "error: " << spec.status().message() << "\n";
        context.exitCode = 2;
        return;
      }
      in.target = *spec;
    }
    if (c->camera.empty() && c->images.empty()) {
      std::cerr << "error: give --camera-poses, or --images with --target\n";
      context.exitCode = 2;
      return;
    }
    in.robotPoses = c->robot;
    in.cameraPoses = c->camera;
    in.imagesDir = c->images;
    context.exitCode = finishImport(session::importCsv(in, c->output), *c);
  });

  auto e = std::make_shared<ImportArgs>();
  e->setup.clear();
  CLI::App* easy = imp->add_subcommand(
      "easy-handeye", "easy_handeye2 samples (.samples), with its calibration (.calib) if given");
  easy->add_option("file", e->easySamples, "samples file (YAML)")->required();
  easy->add_option("--calibration", e->easyCalibration,
                   "easy_handeye or easy_handeye2 calibration file, kept to compare solves with");
  easy->add_option("--setup", e->setup,
                   "eye-in-hand or eye-to-hand, when the samples file does not say");
  easy->add_option("--intrinsics", e->intrinsics,
                   "intrinsics file (OpenCV, ROS camera_info, ViSP XML)");
  easy->add_option("-o,--output", e->output, "session file to write")->required();
  easy->callback([e, &context] {
    std::optional<handeye::Setup> setup;
    if (!e->setup.empty()) {
      handeye::Setup given;
      if (!parseSetupArg(e->setup, &given)) {
        context.exitCode = 2;
        return;
      }
      setup = given;
    }
    auto s = session::importEasyHandEyeSamples(e->easySamples, setup);
    if (s && !e->easyCalibration.empty()) {
      auto c = session::readEasyHandEyeCalibration(e->easyCalibration);
      Status st = c ? session::attachCalibration(*s, *c, e->easyCalibration) : c.status();
      if (!st) s = st;
    }
    context.exitCode = finishImport(std::move(s), *e);
  });

  auto m = std::make_shared<ImportArgs>();
  CLI::App* moveit = imp->add_subcommand(
      "moveit", "MoveIt Calibration pose samples (effector_wrt_world, object_wrt_sensor)");
  moveit->add_option("file", m->moveit, "samples file (JSON or YAML)")->required();
  moveit->add_option("--setup", m->setup, "eye-in-hand or eye-to-hand")->capture_default_str();
  moveit->add_option("-o,--output", m->output, "session file to write")->required();
  moveit->callback([m, &context] {
    handeye::Setup setup;
    if (!parseSetupArg(m->setup, &setup)) {
      context.exitCode = 2;
      return;
    }
    context.exitCode = finishImport(session::importMoveItSamples(m->moveit, setup), *m);
  });
}

}  // namespace hew::cli
