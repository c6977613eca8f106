// `handeye-workbench study servo`: thesis §5.7–5.8 (docs/servo.md "Study").
#include "cli/Command.h"
#include "cli/StudyOutput.h"
#include "servo/ServoStudy.h"

#include <chrono>
#include <iostream>

namespace hew::cli {
namespace {

struct StudyServoArgs {
  std::string out = "study-servo";
  bool quick = false;
};

int runStudyServo(const StudyServoArgs& a) {
  const servo::ServoStudyOptions o =
      a.quick ? servo::ServoStudyOptions::quick() : servo::ServoStudyOptions{};
  if (!prepareStudyFolder(a.out)) return 2;
  ConsoleProgress progress;
  const auto t0 = std::chrono::steady_clock::now();
  auto tables = servo::runServoStudy(o, progress, StopToken());
  if (!tables) {
    std::cerr << "error: " << tables.status().message() << "\n";
    return tables.status().code() == StatusCode::InvalidInput ? 2 : 1;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::vector<std::pair<std::string, const std::string*>> files = {
      {"servo_experiments.csv", &tables->experimentsCsv},
      {"servo_traces.csv", &tables->tracesCsv},
      {"servo_sweep_depth.csv", &tables->depthSweepCsv},
      {"servo_sweep_rotation.csv", &tables->rotationSweepCsv},
      {"servo_constant_jacobian.csv", &tables->jacobianErrorCsv},
      {"servo_summary.md", &tables->summaryMarkdown}};
  if (!writeStudyFiles(a.out, files)) return 2;
  std::cout << tables->summaryMarkdown << "\n"
            << tables->runs.size() << " servo runs and "
            << o.depthOffsetsCm.size() + o.rotationsDeg.size() << " sweep points × 2 Jacobians, "
            << seconds << " s; CSV in " << a.out << "/\n";
  return 0;
}

}  // namespace

void registerStudyServoCommand(CLI::App& app, CommandContext& context) {
  auto args = std::make_shared<StudyServoArgs>();
  CLI::App* cmd = studyCommand(app)->add_subcommand(
      "servo",
      "Thesis §5.7–5.8: visual servo experiments 1–3, error cases a–f, convergence sweeps");
  cmd->add_option("--out", args->out, "output directory for the CSV files")->capture_default_str();
  cmd->add_flag("--quick", args->quick, "coarse sweeps and no traces (used by the tests)");
  cmd->callback([args, &context] { context.exitCode = runStudyServo(*args); });
}

}  // namespace hew::cli
