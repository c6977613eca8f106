// `handeye-workbench study pose`: thesis section 4.10 (README "Pose study").
#include "cli/Command.h"
#include "cli/StudyOutput.h"
#include "pose/PoseStudy.h"

#include <chrono>
#include <iostream>

namespace hew::cli {
namespace {

struct StudyPoseArgs {
  std::string out = "study-pose";
  int trials = 1000;
  int azimuths = 120;
  bool quick = false;
};

int runStudyPose(const StudyPoseArgs& a) {
  pose::PoseStudyOptions o = a.quick ? pose::PoseStudyOptions::quick() : pose::PoseStudyOptions{};
  if (!a.quick) {
    o.rotations = a.trials;
    o.azimuths = a.azimuths;
  }
  std::string why;
  if (!o.check(&why)) {
    std::cerr << "error: " << why << "\n";
    return 2;
  }
  if (!prepareStudyFolder(a.out)) return 2;
  ConsoleProgress progress;
  const auto t0 = std::chrono::steady_clock::now();
  auto tables = pose::runPoseStudy(o, progress, StopToken());
  if (!tables) {
    std::cerr << "error: " << tables.status().message() << "\n";
    return 1;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::vector<std::pair<std::string, const std::string*>> files = {
      {"pose_accuracy.csv", &tables->accuracyCsv},
      {"pose_convergence.csv", &tables->convergenceCsv},
      {"pose_coplanar.csv", &tables->coplanarCsv},
      {"pose_ambiguity.csv", &tables->ambiguityCsv},
      {"pose_iterations.csv", &tables->iterationsCsv},
      {"pose_summary.md", &tables->summaryMarkdown}};
  if (!writeStudyFiles(a.out, files)) return 2;
  std::cout << tables->summaryMarkdown << "\n"
            << o.rotations << " rotations per distance, " << o.azimuths
            << " azimuths per elevation, " << seconds << " s; CSV in " << a.out << "/\n";
  return 0;
}

}  // namespace

void registerStudyPoseCommand(CLI::App& app, CommandContext& context) {
  auto args = std::make_shared<StudyPoseArgs>();
  CLI::App* cmd = studyCommand(app)->add_subcommand(
      "pose", "Thesis section 4.10: pose accuracy, convergence, coplanar ambiguity");
  cmd->add_option("--out", args->out, "output directory for the CSV files")->capture_default_str();
  cmd->add_option("--trials", args->trials, "random rotations per distance (thesis: 1000)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--azimuths", args->azimuths,
                  "azimuths per elevation in the coplanar studies (thesis: 120)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--quick", args->quick,
                "a few seconds: 20 rotations, 12 azimuths (used by the tests)");
  cmd->callback([args, &context] { context.exitCode = runStudyPose(*args); });
}

}  // namespace hew::cli
