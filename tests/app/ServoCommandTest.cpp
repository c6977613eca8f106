// `servo --sim` and `study servo --quick` from the command line: exit codes, the trajectory
// files, and the end-to-end run through rendered images and the tracker.
#include "CliTestSupport.h"

#include <gtest/gtest.h>

using namespace hew::testcli;

TEST(ServoCommand, ConvergesAndWritesTheTrajectory) {
  const fs::path dir = tempDir("servo", "exp1");
  ASSERT_EQ(run("servo --sim --experiment 1 --csv " + (dir / "t.csv").string() + " --json " +
                (dir / "t.json").string()),
            0);
  const auto j = readJson(dir / "t.json");
  EXPECT_TRUE(j["converged"].get<bool>());
  EXPECT_LT(j["final_error_px"].get<double>(), 0.5);
  EXPECT_EQ(j["trajectory"].size(), j["iterations"].get<size_t>() + 1);
  EXPECT_EQ(j["trajectory"][0]["features_px"].size(), 4u);
  const std::string csv = readText(dir / "t.csv");
  EXPECT_EQ(csv.rfind("iteration,error_norm_px,u1_px,v1_px", 0), 0u);
}

TEST(ServoCommand, ThroughRenderedImagesAndTheTracker) {
  const fs::path dir = tempDir("servo", "images");
  ASSERT_EQ(run("servo --sim --images --window depth-adapted --experiment 3 --json " +
                (dir / "t.json").string()),
            0);
  EXPECT_TRUE(readJson(dir / "t.json")["converged"].get<bool>());
}

TEST(ServoCommand, ExitCodesForNonConvergenceAndBadInput) {
  EXPECT_EQ(run("servo --sim --max-iterations 3"), 1);
  EXPECT_EQ(run("servo --experiment 1"), 2);  // no --sim
  EXPECT_EQ(run("servo --sim --case z"), 2);
  EXPECT_EQ(run("servo --sim --jacobian sometimes"), 2);
  EXPECT_EQ(run("servo --sim --gain -1"), 2);
}

TEST(ServoCommand, PrintsTheTwistStreamOnlyWhenAsked) {
  const fs::path dir = tempDir("servo", "twists");
  ASSERT_EQ(run("servo --sim --experiment 1", (dir / "quiet.log").string()), 0);
  EXPECT_EQ(readText(dir / "quiet.log").find("omega_gripper_rad_per_s"), std::string::npos);
  ASSERT_EQ(run("servo --sim --experiment 1 --print-twists", (dir / "stream.log").string()), 0);
  EXPECT_NE(readText(dir / "stream.log").find("\"omega_gripper_rad_per_s\""), std::string::npos);
}

TEST(StudyServoCommand, QuickStudyWritesTheTables) {
  const fs::path dir = tempDir("servo", "study");
  ASSERT_EQ(run("study servo --quick --out " + dir.string()), 0);
  for (const char* f :
       {"servo_experiments.csv", "servo_sweep_depth.csv", "servo_sweep_rotation.csv",
        "servo_constant_jacobian.csv", "servo_summary.md"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  EXPECT_NE(readText(dir / "servo_summary.md").find("reproduced"), std::string::npos);
}
