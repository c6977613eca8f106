#pragma once
// What the e2e tests of the command line share: run the workbench executable (HEW_CLI_EXE)
// with arguments, a fresh temporary folder per test, and reading the files it writes.
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <sys/wait.h>

namespace hew::testcli {

namespace fs = std::filesystem;

// Runs `handeye-workbench ARGS` with stdout and stderr to `log`; returns its exit code.
inline int run(const std::string& args, const std::string& log = "/dev/null") {
  const int rc =
      std::system((std::string(HEW_CLI_EXE) + " " + args + " >" + log + " 2>&1").c_str());
  return WEXITSTATUS(rc);
}

// An empty folder <tmp>/hew_app_<prefix>_<name> (removed first when it exists).
inline fs::path tempDir(const std::string& prefix, const std::string& name) {
  fs::path p = fs::temp_directory_path() / ("hew_app_" + prefix + "_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

inline nlohmann::json readJson(const fs::path& p) {
  std::ifstream f(p);
  return nlohmann::json::parse(f);
}

inline std::string readText(const fs::path& p) {
  std::ifstream f(p);
  return {std::istreambuf_iterator<char>(f), {}};
}

}  // namespace hew::testcli
