// `handeye-workbench study handeye`: thesis section 2.8 (core/study/HandEyeStudy.h).
#include "cli/Command.h"
#include "cli/StudyOutput.h"
#include "study/HandEyeStudy.h"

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
  return runRowStudy(a.options, a.out, "handeye-study", study::runHandEyeStudy,
                     study::handEyeStudyCsv, study::handEyeStudyMarkdown);
}

}  // namespace

void registerStudyHandEyeCommand(CLI::App& app, CommandContext& context) {
  auto args = std::make_shared<StudyArgs>();
  CLI::App* cmd = studyCommand(app)->add_subcommand(
      "handeye",
      "Thesis section 2.8 stability study (fig. 2.8–2.12; also an absolute-pose variant "
      "with OpenCV's five methods)");
  addRowStudyOptions(cmd, args->out, args->options, "handeye-study",
                     "random configurations per point");
  cmd->add_option("--poses", args->options.poses, "samples per configuration (absolute protocol)")
      ->capture_default_str();
  cmd->add_option("--protocol", args->protocols,
                  "positions (the thesis'), motions, absolute; repeatable (default: all)")
      ->check(CLI::IsMember({"positions", "motions", "absolute"}));
  cmd->add_option("--figure", args->options.figures,
                  "only these figures: 2.8 … 2.12, absolute; repeatable (default: all)");
  cmd->callback([args, &context] { context.exitCode = runStudy(*args); });
}

}  // namespace hew::cli
