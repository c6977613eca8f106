#pragma once
// What the `study` commands share: progress on stderr and the output folder's files.

#include "base/Progress.h"
#include "base/Status.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

namespace hew::cli {

// "[42%] study handeye 53/127" on stderr.
class ConsoleProgress final : public ProgressSink {
 public:
  void report(double fraction, const std::string& message) override;
};

// Creates `folder` (before a long run, so that a bad path fails at once); prints the
// reason and returns false when it cannot.
bool prepareStudyFolder(const std::string& folder);

// Creates `folder` and writes each (file name, text) atomically; skips empty texts. On
// failure prints the reason and returns false.
bool writeStudyFiles(const std::string& folder,
                     const std::vector<std::pair<std::string, const std::string*>>& files);

// The options every row study takes: --out (its STEM.csv and STEM.md), --trials, --seed,
// --threads.
template <typename Options>
void addRowStudyOptions(CLI::App* cmd, std::string& folder, Options& o, const std::string& stem,
                        const std::string& trialsHelp) {
  cmd->add_option("--out", folder, "output folder (" + stem + ".csv, " + stem + ".md)")
      ->capture_default_str();
  cmd->add_option("--trials", o.trials, trialsHelp)->capture_default_str();
  cmd->add_option("--seed", o.seed, "random seed")->capture_default_str();
  cmd->add_option("--threads", o.threads, "worker threads (0: one per core)")
      ->capture_default_str();
}

// The flow of a study whose controller returns rows (core/study): check the options, create
// the folder, run with progress on stderr, write STEM.csv and STEM.md, print the summary.
// Exit 0, 1 when the run failed, 2 on bad options or an unwritable folder.
template <typename Options, typename Run, typename Csv, typename Markdown>
int runRowStudy(const Options& options, const std::string& folder, const std::string& stem, Run run,
                Csv csv, Markdown markdown) {
  if (std::string why; !options.check(&why)) {
    std::cerr << "error: " << why << "\n";
    return 2;
  }
  if (!prepareStudyFolder(folder)) return 2;
  ConsoleProgress progress;
  const auto t0 = std::chrono::steady_clock::now();
  const auto rows = run(options, progress, StopToken());
  if (!rows) {
    std::cerr << "error: " << rows.status().message() << "\n";
    return rows.status().code() == StatusCode::InvalidInput ? 2 : 1;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string table = csv(*rows), summary = markdown(*rows);
  if (!writeStudyFiles(folder, {{stem + ".csv", &table}, {stem + ".md", &summary}})) return 2;
  std::cout << summary << "\n"
            << options.trials << " configurations per point, " << seconds << " s; CSV in " << folder
            << "/\n";
  return 0;
}

}  // namespace hew::cli
