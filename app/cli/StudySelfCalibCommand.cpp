// `handeye-workbench study selfcalib`: the synthetic reproduction of thesis Tab. 3.1
// (core/selfcalib/SelfCalibStudy.h): errors.csv (intrinsics and X errors per noise level,
// number of positions 3..7, exact or estimated projective reconstruction, eq. 3.6 alone or
// with the Euclidean bundle), tab31.csv (one run beside the thesis' table) and
// degenerate.csv (the two degenerate motion sets, refused). Exit 1 if one was accepted.
#include "cli/Command.h"
#include "selfcalib/SelfCalibStudy.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace hew::cli {

namespace {

struct StudyArgs {
  std::string out = "study-selfcalib";
  std::string noise = "0,0.1,0.2,0.5";
  selfcalib::StudyOptions options;
};

class ConsoleProgress final : public ProgressSink {
 public:
  void report(double, const std::string& message) override { std::cout << message << "\n"; }
};

int runStudy(StudyArgs a) {
  a.options.noisePx.clear();
  std::stringstream ss(a.noise);
  try {
    for (std::string item; std::getline(ss, item, ',');)
      a.options.noisePx.push_back(std::stod(item));
  } catch (const std::exception&) {
    std::cerr << "error: --noise must be comma-separated numbers (px)\n";
    return 2;
  }
  if (std::string why; !a.options.check(&why)) {
    std::cerr << "error: " << why << "\n";
    return 2;
  }
  std::error_code ec;
  std::filesystem::create_directories(a.out, ec);
  std::ofstream errors(a.out + "/errors.csv"), tab(a.out + "/tab31.csv"),
      deg(a.out + "/degenerate.csv");
  if (!errors || !tab || !deg) {
    std::cerr << "error: cannot write into " << a.out << "\n";
    return 2;
  }
  ConsoleProgress progress;
  const Status st =
      selfcalib::runSelfCalibStudy(a.options, {&errors, &tab, &deg}, progress, StopToken());
  std::cout << "wrote " << a.out << "/errors.csv, tab31.csv, degenerate.csv\n";
  if (!st) {
    std::cerr << "error: " << st.message() << "\n";
    return st.code() == StatusCode::InvalidInput ? 2 : 1;
  }
  return 0;
}

}  // namespace

void registerStudySelfCalibCommand(CLI::App& app, CommandContext& context) {
  auto a = std::make_shared<StudyArgs>();
  CLI::App* cmd = studyCommand(app)->add_subcommand(
      "selfcalib", "Self-calibration without a target: thesis Tab. 3.1 (chapter 3)");
  cmd->add_option("--out", a->out, "output folder")->capture_default_str();
  cmd->add_option("--trials", a->options.trials, "trials per cell")->capture_default_str();
  cmd->add_option("--seed", a->options.seed, "random seed")->capture_default_str();
  cmd->add_option("--noise", a->noise, "comma-separated pixel noise levels")->capture_default_str();
  cmd->callback([a, &context] { context.exitCode = runStudy(*a); });
}

}  // namespace hew::cli
