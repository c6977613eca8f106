#pragma once
// What the `study` commands share: progress on stderr and the output folder's files.

#include "base/Progress.h"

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

}  // namespace hew::cli
