// `handeye-workbench study projection`: MY = M'YB against AX = XB on a non-coplanar rig
// (thesis Tab. 2.2–2.3; core/study/ProjectionStudy.h).
#include "cli/Command.h"
#include "cli/StudyOutput.h"
#include "study/ProjectionStudy.h"

namespace hew::cli {

namespace {

struct Args {
  std::string out = "study-projection";
  study::ProjectionStudyOptions options;
};

int runStudy(const Args& a) {
  return runRowStudy(a.options, a.out, "projection-study", study::runProjectionStudy,
                     study::projectionStudyCsv, study::projectionStudyMarkdown);
}

}  // namespace

void registerStudyProjectionCommand(CLI::App& app, CommandContext& context) {
  auto args = std::make_shared<Args>();
  CLI::App* cmd = studyCommand(app)->add_subcommand(
      "projection",
      "Thesis Tab. 2.2–2.3: MY = M'YB against AX = XB on a synthetic non-coplanar rig");
  addRowStudyOptions(cmd, args->out, args->options, "projection-study", "configurations per row");
  cmd->callback([args, &context] { context.exitCode = runStudy(*args); });
}

}  // namespace hew::cli
