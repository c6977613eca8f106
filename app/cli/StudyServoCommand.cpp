// `handeye-workbench study servo`: thesis §5.7–5.8 (docs/servo.md "Study").
#include "cli/Command.h"
#include "servo/ServoStudy.h"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace hew::cli {
namespace {

struct StudyServoArgs {
  std::string out = "study-servo";
  bool quick = false;
};

class ConsoleProgress final : public ProgressSink {
 public:
  void report(double fraction, const std::string& message) override {
    std::cerr << "[" << static_cast<int>(100 * fraction) << "%] " << message << "\n";
  }
};

int runStudyServo(const StudyServoArgs& a) {
  const servo::ServoStudyOptions o =
      a.quick ? servo::ServoStudyOptions::quick() : servo::ServoStudyOptions{};
  std::error_code ec;
  std::filesystem::create_directories(a.out, ec);
  if (ec) {
    std::cerr << "error: cannot create output directory '" << a.out << "': " << ec.message()
              << "\n";
    return 2;
  }
  ConsoleProgress progress;
  const auto t0 = std::chrono::steady_clock::now();
  auto tables = servo::runServoStudy(o, progress, StopToken());
  if (!tables) {
    std::cerr << "error: " << tables.status().message() << "\n";
    return tables.status().code() == StatusCode::InvalidInput ? 2 : 1;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::pair<const char*, const std::string*> files[] = {
      {"servo_experiments.csv", &tables->experimentsCsv},
      {"servo_traces.csv", &tables->tracesCsv},
      {"servo_sweep_depth.csv", &tables->depthSweepCsv},
      {"servo_sweep_rotation.csv", &tables->rotationSweepCsv},
      {"servo_constant_jacobian.csv", &tables->jacobianErrorCsv},
      {"servo_summary.md", &tables->summaryMarkdown}};
  for (const auto& [name, text] : files) {
    if (text->empty()) continue;
    const std::filesystem::path path = std::filesystem::path(a.out) / name;
    std::ofstream f(path);
    if (!(f << *text)) {
      std::cerr << "error: cannot write " << path << "\n";
      return 2;
    }
  }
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
