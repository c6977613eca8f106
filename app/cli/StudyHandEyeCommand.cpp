// `handeye-workbench study handeye`: thesis section 2.8 (core/study/HandEyeStudy.h).
#include "cli/Command.h"
#include "cli/StudyOutput.h"
#include "study/HandEyeStudy.h"

#include <chrono>
#include <iostream>

namespace hew::cli {

namespace {

struct StudyArgs {
  std::string out = "study-handeye";
  study::HandEyeStudyOptions options;
  std::vector<std::string> protocols;
};

int runStudy(StudyArgs a) {
  if (!a.protocols.empty()) {
    a.options.protocols.clear();
    for (const auto& p : a.protocols)
      a.options.protocols.push_back(p == "positions" ? study::HandEyeProtocol::Positions
                                    : p == "motions" ? study::HandEyeProtocol::Motions
                                                     : study::HandEyeProtocol::Absolute);
  }
  if (std::string why; !a.options.check(&why)) {
    std::cerr << "error: " << why << "\n";
    return 2;
  }
  if (!prepareStudyFolder(a.out)) return 2;
  ConsoleProgress progress;
  const auto t0 = std::chrono::steady_clock::now();
  const auto rows = study::runHandEyeStudy(a.options, progress, StopToken());
  if (!rows) {
    std::cerr << "error: " << rows.status().message() << "\n";
    return rows.status().code() == StatusCode::InvalidInput ? 2 : 1;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string csv = study::handEyeStudyCsv(*rows);
  const std::string summary = study::handEyeStudyMarkdown(*rows);
  if (!writeStudyFiles(a.out, {{"handeye-study.csv", &csv}, {"handeye-study.md", &summary}}))
    return 2;
  std::cout << summary << "\n"
            << a.options.trials << " configurations per point, " << seconds << " s; CSV in "
            << a.out << "/\n";
  return 0;
}

}  // namespace

void registerStudyHandEyeCommand(CLI::App& app, CommandContext& context) {
  auto args = std::make_shared<StudyArgs>();
  CLI::App* cmd = studyCommand(app)->add_subcommand(
      "handeye",
      "Thesis section 2.8 stability study (fig. 2.8–2.12; also an absolute-pose variant "
      "with OpenCV's five methods)");
  cmd->add_option("--out", args->out, "output folder (handeye-study.csv, handeye-study.md)")
      ->capture_default_str();
  cmd->add_option("--trials", args->options.trials, "random configurations per point")
      ->capture_default_str();
  cmd->add_option("--poses", args->options.poses, "samples per configuration (absolute protocol)")
      ->capture_default_str();
  cmd->add_option("--seed", args->options.seed, "random seed")->capture_default_str();
  cmd->add_option("--protocol", args->protocols,
                  "positions (the thesis'), motions, absolute; repeatable (default: all)")
      ->check(CLI::IsMember({"positions", "motions", "absolute"}));
  cmd->add_option("--figure", args->options.figures,
                  "only these figures: 2.8 … 2.12, absolute; repeatable (default: all)");
  cmd->add_option("--threads", args->options.threads, "worker threads (0: one per core)")
      ->capture_default_str();
  cmd->callback([args, &context] { context.exitCode = runStudy(*args); });
}

}  // namespace hew::cli
