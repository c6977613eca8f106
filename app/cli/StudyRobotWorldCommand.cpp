// `handeye-workbench study robot-world`: thesis section 2.10.3 (core/study/RobotWorldStudy.h).
#include "cli/Command.h"
#include "cli/StudyOutput.h"
#include "study/RobotWorldStudy.h"

namespace hew::cli {

namespace {

struct Args {
  std::string out = "study-robot-world";
  study::RobotWorldStudyOptions options;
};

int runStudy(const Args& a) {
  return runRowStudy(a.options, a.out, "robot-world-study", study::runRobotWorldStudy,
                     study::robotWorldStudyCsv, study::robotWorldStudyMarkdown);
}

}  // namespace

void registerStudyRobotWorldCommand(CLI::App& app, CommandContext& context) {
  auto args = std::make_shared<Args>();
  CLI::App* cmd = studyCommand(app)->add_subcommand(
      "robot-world",
      "Thesis section 2.10.3: AX = ZB linear vs nonlinear, with OpenCV's Shah and Li");
  addRowStudyOptions(cmd, args->out, args->options, "robot-world-study",
                     "noise configurations per point");
  cmd->add_option("--figure", args->options.figures,
                  "only these figures: 2.16 … 2.19; repeatable (default: all)");
  cmd->callback([args, &context] { context.exitCode = runStudy(*args); });
}

}  // namespace hew::cli
