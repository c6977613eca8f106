// Scale (review D11): 10,000 consistent samples through `import csv` + `calibrate` succeed
// in bounded memory; all-pairs motion sets beyond the limit are refused up front with the
// reason (3,000 samples all-pairs used to die of bad_alloc). No time is asserted (README
// gives the measured wall times); the peak memory of the command is (getrusage of the
// waited children).
#include "CliTestSupport.h"
#include "geometry/Rigid3.h"
#include "geometry/Rotation.h"
#include "session/PoseCsv.h"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <sys/resource.h>
#include <vector>

using namespace hew;
using namespace hew::testcli;

namespace {

geometry::Rigid3 randomPose(std::mt19937& rng, double reachM) {
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> angle(0.2, 2.8);
  const Eigen::Vector3d axis = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
  return {geometry::rotationFromAxisAngle(axis, angle(rng)),
          Eigen::Vector3d(n(rng), n(rng), n(rng)) * reachM};
}

// Eye-in-hand samples: cameraFromTarget = (baseFromGripper gripperFromCamera)⁻¹ baseFromTarget,
// with 0.01° / 0.1 mm noise on the robot poses.
void writeSamples(size_t n, const fs::path& robot, const fs::path& camera) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  const geometry::Rigid3 gripperFromCamera = randomPose(rng, 0.05);
  const geometry::Rigid3 baseFromTarget = randomPose(rng, 0.5);
  std::vector<session::IdentifiedPose> r, c;
  for (size_t i = 0; i < n; ++i) {
    const geometry::Rigid3 baseFromGripper = randomPose(rng, 0.3);
    const std::string id = "s" + std::to_string(i);
    c.push_back({id, (baseFromGripper * gripperFromCamera).inverse() * baseFromTarget});
    const Eigen::Vector3d dr(noise(rng), noise(rng), noise(rng));
    const geometry::Rigid3 jitter(geometry::rotationFromRotationVector(dr * 1.745e-4),
                                  Eigen::Vector3d(noise(rng), noise(rng), noise(rng)) * 1e-4);
    r.push_back({id, baseFromGripper * jitter});
  }
  ASSERT_TRUE(session::writePoseCsv(robot.string(), r));
  ASSERT_TRUE(session::writePoseCsv(camera.string(), c));
}

long childrenMaxRssMb() {
  rusage u{};
  getrusage(RUSAGE_CHILDREN, &u);
  return u.ru_maxrss / 1024;  // kB on Linux
}

}  // namespace

TEST(Scale, TenThousandSamplesCalibrateInBoundedMemory) {
  const fs::path dir = tempDir("scale", "10k");
  writeSamples(10000, dir / "r.csv", dir / "c.csv");
  const std::string session = (dir / "s.json").string();
  ASSERT_EQ(run("import csv --robot-poses " + (dir / "r.csv").string() + " --camera-poses " +
                (dir / "c.csv").string() + " -o " + session),
            0);
  ASSERT_EQ(run("calibrate " + session + " --json " + (dir / "out.json").string(),
                (dir / "calibrate.log").string()),
            0)
      << readText(dir / "calibrate.log");
  const auto j = readJson(dir / "out.json");
  EXPECT_TRUE(j.contains("selected_method") || j.contains("result")) << j.dump().substr(0, 400);
  EXPECT_LT(childrenMaxRssMb(), 1024) << "peak RSS of import/calibrate";
}

// Before: std::bad_alloc after 47 s at 3.5 GB (SIGABRT under a 4 GB cap).
TEST(Scale, AllPairsBeyondTheMotionLimitIsRefusedUpFront) {
  const fs::path dir = tempDir("scale", "allpairs");
  writeSamples(3000, dir / "r.csv", dir / "c.csv");
  const fs::path log = dir / "solve.log";
  EXPECT_EQ(run("solve --robot-poses " + (dir / "r.csv").string() + " --camera-poses " +
                    (dir / "c.csv").string() + " --motions all-pairs --method tsai-lenz",
                log.string()),
            2);
  const std::string text = readText(log);
  EXPECT_NE(text.find("4498500 motions, beyond the limit"), std::string::npos) << text;
  EXPECT_NE(text.find("--motions consecutive"), std::string::npos) << text;
}

// 1,000 samples all-pairs (499,500 motions) is beyond the limit too; 600 (179,700) is not,
// and its result JSON summarises the per-motion residuals instead of listing them.
TEST(Scale, LargeMotionSetsWriteASummaryNotEveryMotion) {
  const fs::path dir = tempDir("scale", "summary");
  writeSamples(600, dir / "r.csv", dir / "c.csv");
  ASSERT_EQ(run("solve --robot-poses " + (dir / "r.csv").string() + " --camera-poses " +
                    (dir / "c.csv").string() + " --motions all-pairs --method tsai-lenz --json " +
                    (dir / "out.json").string(),
                (dir / "solve.log").string()),
            0)
      << readText(dir / "solve.log");
  EXPECT_LT(fs::file_size(dir / "out.json"), 5u << 20);
  const std::string text = readText(dir / "out.json");
  EXPECT_NE(text.find("per_motion_rotation_deg_summary"), std::string::npos);
  EXPECT_NE(text.find("screw_invariants_summary"), std::string::npos);
}
