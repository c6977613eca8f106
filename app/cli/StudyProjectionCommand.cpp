// `handeye-workbench study projection`: MY = M'YB against AX = XB on a non-coplanar rig
// (thesis Tab. 2.2–2.3; core/study/ProjectionStudy.h).
#include "cli/Command.h"
#include "cli/StudyOutput.h"
#include "study/ProjectionStudy.h"

#include <chrono>
#include <iostream>

namespace hew::cli {

namespace {

struct Args {
  std::string out = "study-projection";
  study::ProjectionStudyOptions options;
};

int runStudy(const Args& a) {
  if (std::string why; !a.options.check(&why)) {
    std::cerr << "error: " << why << "\n";
    return 2;
  }
  if (!prepareStudyFolder(a.out)) return 2;
  ConsoleProgress progress;
  const auto t0 = std::chrono::steady_clock::now();
  const auto rows = study::runProjectionStudy(a.options, progress, StopToken());
  if (!rows) {
    std::cerr << "error: " << rows.status().message() << "\n";
    return rows.status().code() == StatusCode::InvalidInput ? 2 : 1;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string csv = study::projectionStudyCsv(*rows);
  const std::string summary = study::projectionStudyMarkdown(*rows);
  if (!writeStudyFiles(a.out, {{"projection-study.csv", &csv}, {"projection-study.md", &summary}}))
    return 2;
  std::cout << summary << "\n"
            << a.options.trials << " configurations per row, " << seconds << " s; CSV in " << a.out
            << "/\n";
  return 0;
}

}  // namespace

void registerStudyProjectionCommand(CLI::App& app, CommandContext& context) {
  auto args = std::make_shared<Args>();
  CLI::App* cmd = studyCommand(app)->add_subcommand(
      "projection",
      "Thesis Tab. 2.2–2.3: MY = M'YB against AX = XB on a synthetic non-coplanar rig");
  cmd->add_option("--out", args->out, "output folder (projection-study.csv, .md)")
      ->capture_default_str();
  cmd->add_option("--trials", args->options.trials, "configurations per row")
      ->capture_default_str();
  cmd->add_option("--seed", args->options.seed, "random seed")->capture_default_str();
  cmd->add_option("--threads", args->options.threads, "worker threads (0: one per core)")
      ->capture_default_str();
  cmd->callback([args, &context] { context.exitCode = runStudy(*args); });
}

}  // namespace hew::cli
