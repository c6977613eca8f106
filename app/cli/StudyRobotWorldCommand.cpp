// `handeye-workbench study robot-world`: thesis section 2.10.3 (core/study/RobotWorldStudy.h).
#include "cli/Command.h"
#include "cli/StudyOutput.h"
#include "study/RobotWorldStudy.h"

#include <chrono>
#include <iostream>

namespace hew::cli {

namespace {

struct Args {
  std::string out = "study-robot-world";
  study::RobotWorldStudyOptions options;
};

int runStudy(const Args& a) {
  if (std::string why; !a.options.check(&why)) {
    std::cerr << "error: " << why << "\n";
    return 2;
  }
  if (!prepareStudyFolder(a.out)) return 2;
  ConsoleProgress progress;
  const auto t0 = std::chrono::steady_clock::now();
  const auto rows = study::runRobotWorldStudy(a.options, progress, StopToken());
  if (!rows) {
    std::cerr << "error: " << rows.status().message() << "\n";
    return rows.status().code() == StatusCode::InvalidInput ? 2 : 1;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string csv = study::robotWorldStudyCsv(*rows);
  const std::string summary = study::robotWorldStudyMarkdown(*rows);
  if (!writeStudyFiles(a.out,
                       {{"robot-world-study.csv", &csv}, {"robot-world-study.md", &summary}}))
    return 2;
  std::cout << summary << "\n"
            << a.options.trials << " configurations per point, " << seconds << " s; CSV in "
            << a.out << "/\n";
  return 0;
}

}  // namespace

void registerStudyRobotWorldCommand(CLI::App& app, CommandContext& context) {
  auto args = std::make_shared<Args>();
  CLI::App* cmd = studyCommand(app)->add_subcommand(
      "robot-world",
      "Thesis section 2.10.3: AX = ZB linear vs nonlinear, with OpenCV's Shah and Li");
  cmd->add_option("--out", args->out, "output folder (robot-world-study.csv, .md)")
      ->capture_default_str();
  cmd->add_option("--trials", args->options.trials, "noise configurations per point")
      ->capture_default_str();
  cmd->add_option("--seed", args->options.seed, "random seed")->capture_default_str();
  cmd->add_option("--figure", args->options.figures,
                  "only these figures: 2.16 … 2.19; repeatable (default: all)");
  cmd->add_option("--threads", args->options.threads, "worker threads (0: one per core)")
      ->capture_default_str();
  cmd->callback([args, &context] { context.exitCode = runStudy(*args); });
}

}  // namespace hew::cli
