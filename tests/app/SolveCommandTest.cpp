// End-to-end: the `solve` command on the sample session, its JSON contract, and bad input.
#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {

struct RunResult {
  int exitCode;
  std::string output;  // stdout + stderr
};

RunResult run(const std::string& args) {
  const std::string cmd = std::string(HEW_CLI_EXE) + " " + args + " 2>&1";
  RunResult r{-1, ""};
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), buf.size(), pipe)) r.output += buf.data();
  const int status = pclose(pipe);
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

const std::string kSample = std::string(HEW_SOURCE_DIR) + "/projects/sample-eye-in-hand/";

fs::path tempDir() {
  const fs::path d = fs::temp_directory_path() / ("hew-solve-test-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& s) { std::ofstream(p) << s; }

}  // namespace

TEST(SolveCommand, SampleSessionJsonContract) {
  const fs::path out = tempDir() / "result.json";
  const auto r = run("solve --robot-poses " + kSample + "robot_poses.csv --camera-poses " +
                     kSample + "camera_poses.csv --json " + out.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  std::ifstream in(out);
  const auto j = nlohmann::json::parse(in);
  ASSERT_EQ(j["results"].size(), 4u);
  EXPECT_EQ(j["setup"], "eye-in-hand");
  ASSERT_TRUE(j["selected_method"].is_string());
  std::ifstream truthFile(kSample + "truth.json");
  const auto truth = nlohmann::json::parse(truthFile);
  for (const auto& res : j["results"]) {
    ASSERT_TRUE(res["ok"].get<bool>()) << res.dump();
    const auto& m = res["transforms"]["gripper_from_camera"];
    ASSERT_EQ(m.size(), 16u);
    // Within 1 mm of the truth used to generate the sample (noise 0.5 mm per pose).
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(
          m[static_cast<size_t>(4 * k + 3)].get<double>(),
          truth["gripper_from_camera"]["translation_m"][static_cast<size_t>(k)].get<double>(),
          1e-3);
    EXPECT_LT(res["residuals"]["rotation_deg_mean"].get<double>(), 0.2);
    EXPECT_LT(res["residuals"]["translation_m_mean"].get<double>(), 0.002);
    EXPECT_TRUE(res.contains("time_us"));
  }
  EXPECT_TRUE(j["results"][2]["uncertainty"]["available"].get<bool>());
  EXPECT_GT(j["results"][2]["uncertainty"]["rotation_deg_1sigma"].get<double>(), 0.0);
  EXPECT_EQ(j["diagnostics"]["sample_count"], 12);
}

TEST(SolveCommand, MethodAndMotionSetSelection) {
  const auto r =
      run("solve --robot-poses " + kSample + "robot_poses.csv --camera-poses " + kSample +
          "camera_poses.csv --method quaternion --motions consecutive --setup eye-in-hand");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("consecutive"), std::string::npos);
  EXPECT_EQ(r.output.find("tsai-lenz"), std::string::npos);
}

TEST(SolveCommand, BadInputGivesAClearMessageAndExitCode) {
  const fs::path d = tempDir();
  auto r =
      run("solve --robot-poses /nonexistent.csv --camera-poses " + kSample + "camera_poses.csv");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find("cannot open robot poses"), std::string::npos) << r.output;

  write(d / "bad.csv", "id,tx,ty,tz,qx,qy,qz,qw\na,0,0,0,0,0,0,1\nb,0,0,zero,0,0,0,1\n");
  r = run("solve --robot-poses " + (d / "bad.csv").string() + " --camera-poses " + kSample +
          "camera_poses.csv");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find("line 3 column 4"), std::string::npos) << r.output;

  write(d / "wxyz.csv", "id,tx,ty,tz,qx,qy,qz,qw\na,0,0,0,1,0,0,0.5\n");
  r = run("solve --robot-poses " + (d / "wxyz.csv").string() + " --camera-poses " + kSample +
          "camera_poses.csv");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find("norm"), std::string::npos) << r.output;

  r = run("solve --robot-poses " + kSample + "robot_poses.csv --camera-poses " + kSample +
          "camera_poses.csv --method magic");
  EXPECT_EQ(r.exitCode, 2);

  // Degenerate: two matched samples only.
  write(d / "two.csv",
        "id,tx,ty,tz,qx,qy,qz,qw\npose01,0,0,0,0,0,0,1\npose02,0.1,0,0,0,0,0.1,0.99498743710662\n");
  r = run("solve --robot-poses " + (d / "two.csv").string() + " --camera-poses " + kSample +
          "camera_poses.csv");
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("at least 3"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(d / "never-written.json"));
}

TEST(SolveCommand, ProjectionMatricesAndLinesOfSight) {
  // Projection matrices M_i = K [R|t] of the sample's camera poses, scaled arbitrarily.
  const fs::path d = tempDir();
  std::ifstream in(kSample + "camera_poses.csv");
  std::string line;
  std::getline(in, line);
  std::ofstream out(d / "proj.csv");
  out << "id,m11,m12,m13,m14,m21,m22,m23,m24,m31,m32,m33,m34\n";
  int row = 0;
  while (std::getline(in, line)) {
    std::stringstream s(line);
    std::string id;
    std::getline(s, id, ',');
    double v[7];
    for (double& x : v) {
      std::string f;
      std::getline(s, f, ',');
      x = std::stod(f);
    }
    const Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);
    Eigen::Matrix<double, 3, 4> rt;
    rt.leftCols<3>() = q.normalized().toRotationMatrix();
    rt.col(3) = Eigen::Vector3d(v[0], v[1], v[2]);
    Eigen::Matrix3d k;
    k << 600, 0, 320, 0, 600, 240, 0, 0, 1;
    const Eigen::Matrix<double, 3, 4> m = ((row++ % 2) ? -3.0 : 0.5) * (k * rt);
    out << id;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) out << ',' << std::setprecision(17) << m(r, c);
    out << "\n";
  }
  out.close();
  std::ofstream(d / "uv.csv") << "id,u,v\nc,320,240\n";
  const fs::path json = d / "proj.json";
  const auto r = run("solve --robot-poses " + kSample + "robot_poses.csv --projection-matrices " +
                     (d / "proj.csv").string() + " --image-points " + (d / "uv.csv").string() +
                     " --json " + json.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  std::ifstream jin(json);
  const auto j = nlohmann::json::parse(jin);
  EXPECT_EQ(j["problem"], "projection-matrices");
  EXPECT_EQ(j["first_sample_id"], "pose01");
  ASSERT_TRUE(j["results"][0]["transforms"].contains("target_from_gripper"));
  ASSERT_EQ(j["lines_of_sight_in_gripper"].size(), 1u);
  // The base_from_target spread is the same as from the camera poses (same data).
  EXPECT_LT(j["results"][0]["residuals"]["translation_m_mean"].get<double>(), 0.002);
}

TEST(StudyCommand, QuickRunWritesTheCsvAndTheSummary) {
  const fs::path d = tempDir() / "study";
  const auto r = run("study handeye --trials 3 --out " + d.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  std::ifstream in(d / "handeye-study.csv");
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header,
            "figure,protocol,noise,parts,x_rotation,level_pct,translation_level_pct,n,method,e_rot,"
            "e_tr_rel,solved,failures,coverage_1sigma");
  int rows = 0;
  while (std::getline(in, line)) ++rows;
  // positions and motions: 4 × 12 + 8 cases × 4 estimators; absolute: 12 + 3 cases × 8.
  EXPECT_EQ(rows, 2 * (4 * 12 + 8) * 4 + (12 + 3) * 8);
  EXPECT_TRUE(fs::exists(d / "handeye-study.md"));
  // A bad selection is refused before any work, naming the figure.
  const auto bad = run("study handeye --figure 2.7 --out " + d.string());
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_NE(bad.output.find("2.7"), std::string::npos) << bad.output;
}

TEST(StudyCommand, ProjectionQuickRun) {
  const fs::path d = tempDir() / "projstudy";
  const auto r = run("study projection --trials 2 --out " + d.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  std::ifstream in(d / "projection-study.csv");
  std::string line;
  int rows = -1;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 9 * 6);
}

TEST(SolveCommand, RobotWorldNamesBothFrames) {
  const fs::path json = tempDir() / "rw.json";
  const auto r =
      run("solve --problem robot-world --robot-poses " + kSample +
          "robot_poses.csv --camera-poses " + kSample + "camera_poses.csv --json " + json.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("target_from_base"), std::string::npos);
  std::ifstream in(json);
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["problem"], "robot-world");
  ASSERT_EQ(j["results"].size(), 2u);
  for (const auto& res : j["results"]) {
    ASSERT_TRUE(res["ok"].get<bool>()) << res.dump();
    EXPECT_EQ(res["transforms"]["gripper_from_camera"].size(), 16u);
    EXPECT_EQ(res["transforms"]["base_from_target"].size(), 16u);
    EXPECT_LT(res["residuals_axzb"]["translation_m_mean"].get<double>(), 0.002);
  }
  EXPECT_TRUE(j["results"][1]["uncertainty_world"]["available"].get<bool>());
}

TEST(SolveCommand, KukaPresetReadsMillimetresAndAbc) {
  // The sample's robot poses rewritten as KUKA X Y Z (mm) A B C (deg, intrinsic Z-Y'-X'').
  const fs::path d = tempDir();
  std::ifstream in(kSample + "robot_poses.csv");
  std::string line;
  std::getline(in, line);
  std::ofstream out(d / "kuka.csv");
  out << "id,x,y,z,a,b,c\n" << std::setprecision(15);
  while (std::getline(in, line)) {
    std::stringstream s(line);
    std::string id, f;
    std::getline(s, id, ',');
    double v[7];
    for (double& x : v) {
      std::getline(s, f, ',');
      x = std::stod(f);
    }
    const Eigen::Matrix3d r =
        Eigen::Quaterniond(v[6], v[3], v[4], v[5]).normalized().toRotationMatrix();
    const Eigen::Vector3d zyx = r.eulerAngles(2, 1, 0) * 180.0 / M_PI;  // R = Rz(A) Ry(B) Rx(C)
    out << id << ',' << 1000 * v[0] << ',' << 1000 * v[1] << ',' << 1000 * v[2] << ',' << zyx(0)
        << ',' << zyx(1) << ',' << zyx(2) << "\n";
  }
  out.close();
  const fs::path j1 = d / "q.json", j2 = d / "k.json";
  ASSERT_EQ(
      run("solve --method quaternion --robot-poses " + kSample + "robot_poses.csv --camera-poses " +
          kSample + "camera_poses.csv --json " + j1.string())
          .exitCode,
      0);
  const auto r =
      run("solve --method quaternion --preset kuka --robot-poses " + (d / "kuka.csv").string() +
          " --camera-poses " + kSample + "camera_poses.csv --json " + j2.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  std::ifstream a(j1), b(j2);
  const auto ja = nlohmann::json::parse(a), jb = nlohmann::json::parse(b);
  for (size_t k = 0; k < 16; ++k)
    EXPECT_NEAR(ja["results"][0]["transforms"]["gripper_from_camera"][k].get<double>(),
                jb["results"][0]["transforms"]["gripper_from_camera"][k].get<double>(), 1e-9);
  EXPECT_EQ(run("solve --preset motoman --robot-poses " + (d / "kuka.csv").string() +
                " --camera-poses " + kSample + "camera_poses.csv")
                .exitCode,
            2);
}

TEST(StudyCommand, RobotWorldQuickRun) {
  const fs::path d = tempDir() / "rwstudy";
  const auto r = run("study robot-world --trials 2 --out " + d.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  std::ifstream in(d / "robot-world-study.csv");
  std::string line;
  int rows = -1;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, (24 + 12) * 4);
  EXPECT_TRUE(fs::exists(d / "robot-world-study.md"));
}

TEST(SolveCommand, EyeToHandSampleAgainstItsTruth) {
  const std::string dir = std::string(HEW_SOURCE_DIR) + "/projects/sample-eye-to-hand/";
  const fs::path json = tempDir() / "e2h.json";
  const auto r =
      run("solve --setup eye-to-hand --robot-poses " + dir + "robot_poses.csv --camera-poses " +
          dir + "camera_poses.csv --json " + json.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  std::ifstream in(json), t(dir + "truth.json");
  const auto j = nlohmann::json::parse(in);
  const auto truth = nlohmann::json::parse(t);
  EXPECT_EQ(j["results"][0]["residuals"]["of"], "base_from_camera");
  for (const auto& res : j["results"]) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(
          res["transforms"]["base_from_camera"][static_cast<size_t>(4 * k + 3)].get<double>(),
          truth["base_from_camera"]["translation_m"][static_cast<size_t>(k)].get<double>(), 2e-3);
      EXPECT_NEAR(
          res["transforms"]["gripper_from_target"][static_cast<size_t>(4 * k + 3)].get<double>(),
          truth["gripper_from_target"]["translation_m"][static_cast<size_t>(k)].get<double>(),
          2e-3);
    }
  }
}

// Review D6: eye-to-hand data solved with the default --setup eye-in-hand fit nothing (24° /
// 43 mm of spread); `solve` exited 0 without a word. It now fails as `calibrate` would.
TEST(SolveCommand, AMisfitExitsOneWithTheReason) {
  const std::string dir = std::string(HEW_SOURCE_DIR) + "/projects/sample-eye-to-hand/";
  const auto r = run("solve --robot-poses " + dir + "robot_poses.csv --camera-poses " + dir +
                     "camera_poses.csv");
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("FAIL: the recommended result"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("does not fit the data"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("check the setup (eye-in-hand or eye-to-hand)"), std::string::npos);
  // Both sample projects, solved with their own setup, pass.
  EXPECT_EQ(run("solve --robot-poses " + kSample + "robot_poses.csv --camera-poses " + kSample +
                "camera_poses.csv")
                .exitCode,
            0);
  EXPECT_EQ(run("solve --setup eye-to-hand --robot-poses " + dir +
                "robot_poses.csv "
                "--camera-poses " +
                dir + "camera_poses.csv")
                .exitCode,
            0);
}

// Review D3 through the command line: every robot rotation about one axis (a SCARA arm)
// with 0.05° of noise on every pose, like the review's one_axis_noisy.py, exited 0 with X
// tens of degrees off.
TEST(SolveCommand, OneAxisRotationsAreRefused) {
  const fs::path d = tempDir();
  const Eigen::Isometry3d gripperFromCamera =
      Eigen::Translation3d(0.05, 0.01, 0.09) *
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.3, -0.5, 0.8).normalized());
  const Eigen::Isometry3d baseFromTarget =
      Eigen::Translation3d(0.5, 0.1, -0.05) * Eigen::AngleAxisd(2.0, Eigen::Vector3d::UnitX());
  const double angles[] = {44.3, 87.0, 106.4, 159.4, 86.4, 152.0, -169.6, -12.4, 159.6, 53.6};
  const double noise = 0.05 * M_PI / 180.0;
  std::ostringstream robot, camera;
  robot << "id,tx,ty,tz,qx,qy,qz,qw\n" << std::setprecision(17);
  camera << "id,tx,ty,tz,qx,qy,qz,qw\n" << std::setprecision(17);
  auto row = [](std::ostringstream& o, int k, const Eigen::Isometry3d& p) {
    const Eigen::Quaterniond q(p.rotation());
    const Eigen::Vector3d t = p.translation();
    o << "s" << k << "," << t.x() << "," << t.y() << "," << t.z() << "," << q.x() << "," << q.y()
      << "," << q.z() << "," << q.w() << "\n";
  };
  for (int k = 0; k < 10; ++k) {
    const Eigen::Isometry3d baseFromGripper =
        Eigen::Translation3d(0.2 + 0.04 * k, 0.3 * std::sin(k), 0.2 + 0.03 * (k % 4)) *
        Eigen::AngleAxisd(angles[k] * M_PI / 180.0, Eigen::Vector3d::UnitZ());
    const Eigen::Isometry3d cameraFromTarget =
        (baseFromGripper * gripperFromCamera).inverse() * baseFromTarget;
    // The measured poses: 0.05° off about a different axis each time.
    const Eigen::Vector3d a(std::cos(1.3 * k), std::sin(1.3 * k), std::cos(0.7 * k));
    row(robot, k, Eigen::Isometry3d(Eigen::AngleAxisd(noise, a.normalized())) * baseFromGripper);
    row(camera, k,
        Eigen::Isometry3d(
            Eigen::AngleAxisd(noise, a.cross(Eigen::Vector3d::UnitX()).normalized())) *
            cameraFromTarget);
  }
  write(d / "r.csv", robot.str());
  write(d / "c.csv", camera.str());
  const auto r = run("solve --robot-poses " + (d / "r.csv").string() + " --camera-poses " +
                     (d / "c.csv").string());
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("the rotations are all about one axis (SCARA / turntable?)"),
            std::string::npos)
      << r.output;
}
