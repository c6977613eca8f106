// The hostile-input corpus (tests/corpus/README.md): every case directory under
// tests/corpus/cases/ runs the real executable once, and the test checks its exit code, the
// message fragments on stderr (the file and the fix), that no output holds a NaN/Inf/null
// number, that no raw library text reaches the user, and that input files listed as
// "unchanged" are byte-identical after the run. The runner knows no case: adding a directory
// adds a test.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path kCases = fs::path(HEW_SOURCE_DIR) / "tests" / "corpus" / "cases";

std::vector<std::string> caseNames() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(kCases, ec))
    if (e.is_directory() && fs::exists(e.path() / "case.json"))
      names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string readText(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), {}};
}

std::string shellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string substitute(std::string s, const fs::path& caseDir, const fs::path& outDir) {
  const std::pair<std::string, std::string> vars[] = {
      {"@CASE@", caseDir.string()},
      {"@OUT@", outDir.string()},
      {"@PROJECTS@", (fs::path(HEW_SOURCE_DIR) / "projects").string()}};
  for (const auto& [k, v] : vars)
    for (size_t at = s.find(k); at != std::string::npos; at = s.find(k, at + v.size()))
      s.replace(at, k.size(), v);
  return s;
}

// "generate": {"FILE": [{"text": "...", "repeat": N}, ...]} writes each piece N times (1 by
// default): big inputs (10^6 nested arrays) from a few bytes of recipe.
void generate(const nlohmann::json& recipe, const fs::path& caseDir) {
  for (auto it = recipe.begin(); it != recipe.end(); ++it) {
    std::ofstream f(caseDir / it.key(), std::ios::binary);
    for (const auto& piece : it.value()) {
      const std::string text = piece.value("text", std::string());
      const long long n = piece.value("repeat", 1LL);
      for (long long k = 0; k < n; ++k) f << text;
    }
  }
}

// A number that JSON cannot hold shows up as null (nlohmann) or nan/inf (text): a null inside a
// list of numbers, or as the value of a field named with a unit, is a non-finite number.
bool hasNullNumber(const nlohmann::json& j, std::string* where) {
  static const std::regex unitKey(R"(.*_(m|mm|deg|px|rad|us|s|rms|mean|max|min|1sigma)$)");
  if (j.is_array()) {
    bool numbers = false, nulls = false;
    for (const auto& v : j) {
      numbers = numbers || v.is_number();
      nulls = nulls || v.is_null();
      if (hasNullNumber(v, where)) return true;
    }
    if (numbers && nulls) {
      *where = "a list of numbers holding null";
      return true;
    }
  } else if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (it.value().is_null() && std::regex_match(it.key(), unitKey)) {
        *where = it.key() + " is null";
        return true;
      }
      if (hasNullNumber(it.value(), where)) return true;
    }
  }
  return false;
}

std::string nonFiniteText(const std::string& text) {
  static const std::regex bad(R"((^|[^A-Za-z_'])(nan|-?inf)([^A-Za-z_']|$))", std::regex::icase);
  std::smatch m;
  return std::regex_search(text, m, bad) ? m.str(0) : std::string();
}

struct RunResult {
  int exit = -1;
  std::string out, err;
};

RunResult runCase(const nlohmann::json& c, const fs::path& caseDir, const fs::path& outDir) {
  // No display unless the case asks for one: --headless must not need it, and a GUI case says
  // QT_QPA_PLATFORM=offscreen itself. Dialogs would block a test.
  std::string cmd = "cd " + shellQuote(outDir.string()) +
                    " && env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM HEW_NO_DIALOGS=1";
  if (c.contains("env"))
    for (auto it = c["env"].begin(); it != c["env"].end(); ++it)
      cmd += " " + it.key() + "=" + shellQuote(substitute(it.value(), caseDir, outDir));
  cmd += " timeout -s KILL " + std::to_string(c.value("timeout_s", 60)) + " " +
         shellQuote(HEW_CLI_EXE);
  for (const auto& a : c.at("args"))
    cmd += " " + shellQuote(substitute(a.get<std::string>(), caseDir, outDir));
  const fs::path o = outDir / ".stdout", e = outDir / ".stderr";
  cmd += " >" + shellQuote(o.string()) + " 2>" + shellQuote(e.string()) + " </dev/null";
  RunResult r;
  const int status = std::system(cmd.c_str());
  r.exit = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = readText(o);
  r.err = readText(e);
  fs::remove(o);
  fs::remove(e);
  return r;
}

class Corpus : public ::testing::TestWithParam<std::string> {};

TEST_P(Corpus, Case) {
  const std::string name = GetParam();
  const fs::path src = kCases / name;
  const nlohmann::json c = nlohmann::json::parse(readText(src / "case.json"));
  const fs::path root = fs::temp_directory_path() / ("hew-corpus-" + std::to_string(::getpid()));
  const fs::path caseDir = root / name / "case", outDir = root / name / "out";
  fs::remove_all(root / name);
  fs::create_directories(outDir);
  fs::copy(src, caseDir, fs::copy_options::recursive);
  if (c.contains("generate")) generate(c["generate"], caseDir);
  std::vector<std::pair<std::string, std::string>> before;
  for (const auto& f : c.value("unchanged", nlohmann::json::array()))
    before.emplace_back(f.get<std::string>(), readText(caseDir / f.get<std::string>()));

  const RunResult r = runCase(c, caseDir, outDir);
  const std::string log =
      "\n--- stdout:\n" + r.out.substr(0, 2000) + "\n--- stderr:\n" + r.err.substr(0, 2000);
  EXPECT_LT(r.exit, 128) << "crashed or timed out" << log;
  EXPECT_EQ(r.exit, c.at("exit").get<int>()) << log;
  for (const auto& frag : c.value("stderr_contains", nlohmann::json::array()))
    EXPECT_NE(r.err.find(substitute(frag.get<std::string>(), caseDir, outDir)), std::string::npos)
        << "stderr lacks '" << frag.get<std::string>() << "'" << log;
  for (const auto& frag : c.value("stdout_contains", nlohmann::json::array()))
    EXPECT_NE(r.out.find(frag.get<std::string>()), std::string::npos)
        << "stdout lacks '" << frag.get<std::string>() << "'" << log;
  // Raw library text is not a message a technician can act on.
  for (const char* raw : {"[json.exception", "terminate called", "basic_filebuf", "error: stoi",
                          "error: stod", "what():", "Assertion"})
    EXPECT_EQ(r.err.find(raw), std::string::npos) << "raw library text '" << raw << "'" << log;
  EXPECT_EQ(nonFiniteText(r.out), "") << "stdout holds a non-finite number" << log;
  std::error_code ec;
  for (const auto& e : fs::recursive_directory_iterator(outDir, ec)) {
    if (!e.is_regular_file() || e.path().extension() != ".json") continue;
    const auto j = nlohmann::json::parse(readText(e.path()), nullptr, false);
    std::string where;
    EXPECT_FALSE(!j.is_discarded() && hasNullNumber(j, &where))
        << e.path().filename() << ": " << where << log;
  }
  // "files_contain": {"@CASE@/session.json": ["my_field"]}: what a passing run must keep or write.
  if (c.contains("files_contain"))
    for (auto it = c["files_contain"].begin(); it != c["files_contain"].end(); ++it) {
      const std::string text = readText(substitute(it.key(), caseDir, outDir));
      for (const auto& frag : it.value())
        EXPECT_NE(text.find(frag.get<std::string>()), std::string::npos)
            << it.key() << " lacks '" << frag.get<std::string>() << "'" << log;
    }
  for (const auto& [file, content] : before)
    EXPECT_TRUE(readText(caseDir / file) == content) << file << " changed by a failing run" << log;
  if (!HasFailure()) fs::remove_all(root / name);
}

std::string testName(const ::testing::TestParamInfo<std::string>& info) {
  std::string n = info.param;
  for (char& ch : n)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(Cases, Corpus, ::testing::ValuesIn(caseNames()), testName);

TEST(CorpusSize, AtLeastOneHundredCases) { EXPECT_GE(caseNames().size(), 100U); }

}  // namespace
