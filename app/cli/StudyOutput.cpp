#include "cli/StudyOutput.h"

#include "session/PoseCsv.h"

#include <filesystem>
#include <iostream>

namespace hew::cli {

void ConsoleProgress::report(double fraction, const std::string& message) {
  std::cerr << "[" << static_cast<int>(100 * fraction) << "%] " << message << "\n";
}

bool prepareStudyFolder(const std::string& folder) {
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) {
    std::cerr << "error: cannot create output folder '" << folder << "': " << ec.message() << "\n";
    return false;
  }
  return true;
}

bool writeStudyFiles(const std::string& folder,
                     const std::vector<std::pair<std::string, const std::string*>>& files) {
  if (!prepareStudyFolder(folder)) return false;
  for (const auto& [name, text] : files) {
    if (text->empty()) continue;
    const Status st =
        session::writeFileAtomically((std::filesystem::path(folder) / name).string(), *text);
    if (!st.isOk()) {
      std::cerr << "error: " << st.message() << "\n";
      return false;
    }
  }
  return true;
}

}  // namespace hew::cli
