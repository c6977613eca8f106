// Issue 12's accuracy claims on the synthetic protocol (tests/support/HandEyeProtocol.h:
// rotation noise 0.01 rad and translation noise 2 mm per axis on both poses of every sample,
// 20 seeds), against OpenCV 4.6's calibrateHandEye on identical data in the same process:
//   - the recommended result's mean error ≤ 0.9× OpenCV's best fixed method, in rotation and
//     in translation, at n = 10 and n = 30;
//   - our weighted quaternion no worse than OpenCV's Horaud (the same method on paper).
// HEW_PROTOCOL_SEEDS=200 runs more seeds (the table is printed either way).
#include "HandEyeProtocol.h"
#include "handeye/HandEye.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <map>

namespace hew {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

struct Mean {
  double rot = 0.0, tr = 0.0;
  int n = 0, failures = 0;
  void add(const geometry::Rigid3& e, const geometry::Rigid3& truth) {
    rot += geometry::angleBetween(e.rotation(), truth.rotation()) * kRadToDeg;
    tr += (e.translation() - truth.translation()).norm() * 1000.0;
    ++n;
  }
  double r() const { return n ? rot / n : 1e300; }
  double t() const { return n ? tr / n : 1e300; }
};

std::map<std::string, Mean> runProtocol(int n, int seeds) {
  std::map<std::string, Mean> m;
  handeye::HandEyeOptions o;
  o.methods = {handeye::Method::TsaiLenz,         handeye::Method::Quaternion,
               handeye::Method::TsaiLenzWeighted, handeye::Method::QuaternionWeighted,
               handeye::Method::Nonlinear,        handeye::Method::MaximumLikelihood};
  for (int seed = 1; seed <= seeds; ++seed) {
    const auto scene = protocol::makeScene(static_cast<unsigned>(1000 * n + seed), n, 0.01, 0.002);
    auto report = handeye::solveHandEye(scene.samples, o);
    if (!report) {
      ADD_FAILURE() << report.status().message();
      continue;
    }
    for (const auto& r : report->results) {
      if (r.ok)
        m[handeye::methodName(r.method)].add(r.handEye, scene.gripperFromCamera);
      else
        ++m[handeye::methodName(r.method)].failures;
    }
    if (report->selected >= 0)
      m["recommended"].add(report->results[report->selected].handEye, scene.gripperFromCamera);
    else
      ++m["recommended"].failures;
    for (const auto& [name, method] : protocol::openCvMethods()) {
      auto x = protocol::openCvHandEye(scene.samples, method);
      if (x)
        m[name].add(*x, scene.gripperFromCamera);
      else
        ++m[name].failures;
    }
  }
  return m;
}

int seedCount() {
  const char* env = std::getenv("HEW_PROTOCOL_SEEDS");
  return env ? std::max(1, std::atoi(env)) : 20;
}

class AccuracyClaim : public ::testing::TestWithParam<int> {};

TEST_P(AccuracyClaim, RecommendedBeatsOpenCvsBestFixedMethod) {
  const int n = GetParam(), seeds = seedCount();
  const auto m = runProtocol(n, seeds);
  double bestR = 1e300, bestT = 1e300;
  std::string bestRName, bestTName;
  for (const auto& [name, method] : protocol::openCvMethods()) {
    const Mean& e = m.at(name);
    if (e.r() < bestR) bestR = e.r(), bestRName = name;
    if (e.t() < bestT) bestT = e.t(), bestTName = name;
  }
  std::printf("n = %d, %d seeds: mean error of gripper_from_camera against truth\n", n, seeds);
  for (const auto& [name, e] : m)
    std::printf("  %-22s %8.4f deg (%.2fx best OpenCV)  %8.3f mm (%.2fx)  failures %d\n",
                name.c_str(), e.r(), e.r() / bestR, e.t(), e.t() / bestT, e.failures);
  std::printf("  best OpenCV: %s in rotation, %s in translation\n", bestRName.c_str(),
              bestTName.c_str());
  const Mean& rec = m.at("recommended");
  EXPECT_EQ(rec.failures, 0);
  EXPECT_LE(rec.r(), 0.9 * bestR);
  EXPECT_LE(rec.t(), 0.9 * bestT);
  // The same method as Horaud's on paper: equal up to rounding.
  EXPECT_LE(m.at("quaternion-weighted").r(), 1.001 * m.at("opencv-horaud").r());
}

INSTANTIATE_TEST_SUITE_P(Protocol, AccuracyClaim, ::testing::Values(10, 30));

}  // namespace
}  // namespace hew
