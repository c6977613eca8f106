#include "cli/JsonOutput.h"

#include <iostream>

namespace hew::cli {

bool writeJsonOutput(const std::string& path, const nlohmann::json& j) {
  if (path.empty()) return true;
  std::string why;
  if (!writeJsonFile(path, j, &why)) {
    std::cerr << "error: " << why << "\n";
    return false;
  }
  std::cout << "wrote " << path << "\n";
  return true;
}

}  // namespace hew::cli
