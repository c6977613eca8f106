// The Tab. 3.1 study (core/selfcalib/SelfCalibStudy.h) on a reduced grid, with the claims it
// must show. HEW_STUDY_OUT, HEW_STUDY_TRIALS and HEW_STUDY_NOISE (comma-separated) run the full
// study from here (docs/selfcalib.md).
#include "selfcalib/SelfCalibStudy.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace hew::selfcalib {
namespace {

struct Row {
  std::string projective, stage;
  int positions = 0, failures = 0;
  double noise = 0, alphaUPct = 0, rotDeg = 0, transMm = 0;
};

std::vector<Row> parse(const std::string& csv) {
  std::vector<Row> rows;
  std::stringstream in(csv);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ls(line);
    for (std::string x; std::getline(ls, x, ',');) f.push_back(x);
    if (f.size() < 13) continue;
    Row r{f[0],
          f[3],
          std::stoi(f[1]),
          std::stoi(f[5]),
          std::stod(f[2]),
          f[6].empty() ? -1 : std::stod(f[6]),
          f[11].empty() ? -1 : std::stod(f[11]),
          f[12].empty() ? -1 : std::stod(f[12])};
    rows.push_back(r);
  }
  return rows;
}

TEST(SelfCalibStudy, Tab31Claims) {
  StudyOptions o;
  o.trials = std::getenv("HEW_STUDY_TRIALS") ? std::atoi(std::getenv("HEW_STUDY_TRIALS")) : 2;
  o.noisePx = {0.0, 0.2};
  if (const char* n = std::getenv("HEW_STUDY_NOISE")) {
    o.noisePx.clear();
    std::stringstream ss(n);
    for (std::string x; std::getline(ss, x, ',');) o.noisePx.push_back(std::stod(x));
  }
  std::ostringstream errors, tab, deg;
  NullProgress progress;
  const Status st = runSelfCalibStudy(o, {&errors, &tab, &deg}, progress, StopToken());
  EXPECT_TRUE(st.isOk()) << st.message();
  std::printf("%s\n%s\n%s\n", errors.str().c_str(), tab.str().c_str(), deg.str().c_str());
  if (const char* dir = std::getenv("HEW_STUDY_OUT")) {
    std::filesystem::create_directories(dir);
    std::ofstream(std::string(dir) + "/errors.csv") << errors.str();
    std::ofstream(std::string(dir) + "/tab31.csv") << tab.str();
    std::ofstream(std::string(dir) + "/degenerate.csv") << deg.str();
  }
  EXPECT_NE(deg.str().find("parallel-axes,yes"), std::string::npos);
  EXPECT_NE(deg.str().find("zero-pitch,yes"), std::string::npos);
  const auto rows = parse(errors.str());
  ASSERT_EQ(rows.size(), 2u * 2u * o.noisePx.size() * 5u);
  for (const Row& r : rows) {
    EXPECT_EQ(r.failures, 0) << r.projective << " " << r.positions << " " << r.noise << " "
                             << r.stage;
    // Exact projective reconstruction: eq. 3.6 alone is exact whatever the image noise.
    if (r.projective == "exact" && r.stage == "eq36") {
      EXPECT_LT(r.alphaUPct, 1e-6);
      EXPECT_LT(r.rotDeg, 1e-6);
    }
    // σ = 0.2 px, 7 positions, estimated reconstruction + bundle: well inside Tab. 3.1's spread.
    if (r.projective == "estimated" && r.stage == "bundle" && r.positions == 7 && r.noise > 0.1 &&
        r.noise < 0.3) {
      EXPECT_LT(r.alphaUPct, 1.0);
      EXPECT_LT(r.rotDeg, 0.5);
      EXPECT_LT(r.transMm, 5.0);
    }
  }
}

}  // namespace
}  // namespace hew::selfcalib
