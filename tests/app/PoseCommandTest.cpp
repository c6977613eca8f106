// End-to-end: `handeye-workbench pose` on synthetic CSV files, JSON parsed back, and
// `study pose --quick`.
#include "pose/PinholeIntrinsics.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

namespace {

namespace fs = std::filesystem;

struct Files {
  fs::path dir, model, image, json;
};

int run(const std::string& args, std::string* output = nullptr) {
  const std::string cmd = std::string(HEW_CLI_EXE) + " " + args + " > " +
                          (fs::temp_directory_path() / "hew_pose_out.txt").string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  if (output) {
    std::ifstream f(fs::temp_directory_path() / "hew_pose_out.txt");
    output->assign(std::istreambuf_iterator<char>(f), {});
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

const Eigen::Matrix3d kRotation =
    Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 0.5).normalized()).toRotationMatrix();
const Eigen::Vector3d kTranslation(0.04, -0.03, 0.7);
const char* kIntrinsics = "800,790,320,240";

Files write(const std::string& name, const std::vector<Eigen::Vector3d>& model,
            bool extraImageId = false) {
  Files f;
  f.dir = fs::temp_directory_path() / ("hew_pose_" + name);
  fs::create_directories(f.dir);
  f.model = f.dir / "model.csv";
  f.image = f.dir / "image.csv";
  f.json = f.dir / "out.json";
  std::ofstream m(f.model), p(f.image);
  m << "id,X,Y,Z\n";
  p << "id,u,v\n";
  hew::pose::PinholeIntrinsics k;
  k.fx = 800;
  k.fy = 790;
  k.cx = 320;
  k.cy = 240;
  m.precision(17);
  p.precision(17);
  for (size_t i = 0; i < model.size(); ++i) {
    m << "pt" << i << "," << model[i].x() << "," << model[i].y() << "," << model[i].z() << "\n";
    const Eigen::Vector2d px = hew::pose::projectToPixel(k, kRotation * model[i] + kTranslation);
    p << "pt" << i << "," << px.x() << "," << px.y() << "\n";
  }
  if (extraImageId) p << "stray,100,100\n";
  return f;
}

std::vector<Eigen::Vector3d> cube() {
  std::vector<Eigen::Vector3d> c;
  for (int i = 0; i < 8; ++i)
    c.emplace_back(0.1 * (i & 1), 0.1 * ((i >> 1) & 1), 0.1 * ((i >> 2) & 1));
  return c;
}

TEST(PoseCommand, AllMethodsJsonRoundTrip) {
  const Files f = write("cube", cube());
  std::string out;
  ASSERT_EQ(run("pose --model " + f.model.string() + " --image-points " + f.image.string() +
                    " --intrinsics " + kIntrinsics + " --method all --json " + f.json.string(),
                &out),
            0)
      << out;
  EXPECT_NE(out.find("paraperspective"), std::string::npos);
  std::ifstream in(f.json);
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j["results"].size(), 5u);
  std::vector<std::string> names;
  for (const auto& r : j["results"]) {
    names.push_back(r["method"]);
    ASSERT_TRUE(r["ok"].get<bool>()) << r.dump();
    const auto t = r["transforms"]["camera_from_object"].get<std::vector<double>>();
    ASSERT_EQ(t.size(), 16u);
    for (int i = 0; i < 3; ++i) {
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(t[4 * i + c], kRotation(i, c), 1e-7) << r["method"];
      EXPECT_NEAR(t[4 * i + 3], kTranslation[i], 1e-7) << r["method"];
    }
    EXPECT_EQ(t[15], 1.0);
    EXPECT_TRUE(r["converged"].get<bool>());
    EXPECT_GE(r["iterations"].get<int>(), 0);
    EXPECT_LT(r["reprojection_px_rms"].get<double>(), 1e-4);
    EXPECT_GT(r["time_us"].get<double>(), 0.0);
    EXPECT_FALSE(r.contains("solutions"));
  }
  EXPECT_EQ(names, (std::vector<std::string>{"weak-perspective", "paraperspective", "nonlinear",
                                             "opencv-iterative", "opencv-sqpnp"}));
}

TEST(PoseCommand, CoplanarListsBothSolutions) {
  const std::vector<Eigen::Vector3d> plane = {
      {0, 0, 0}, {0.1, 0, 0}, {0.1, 0.1, 0}, {0, 0.1, 0}, {0.05, 0.03, 0}};
  const Files f = write("plane", plane);
  std::string out;
  ASSERT_EQ(run("pose --model " + f.model.string() + " --image-points " + f.image.string() +
                    " --intrinsics " + kIntrinsics + " --method paraperspective --json " +
                    f.json.string(),
                &out),
            0)
      << out;
  std::ifstream in(f.json);
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j["results"].size(), 1u);
  const auto& r = j["results"][0];
  ASSERT_TRUE(r["coplanar"].get<bool>());
  ASSERT_GE(r["solutions"].size(), 1u);
  EXPECT_TRUE(r.contains("ambiguous"));
  const auto t = r["solutions"][0]["camera_from_object"].get<std::vector<double>>();
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(t[4 * i + 3], kTranslation[i], 1e-6);
  EXPECT_LT(r["solutions"][0]["reprojection_px_rms"].get<double>(), 1e-4);
}

TEST(PoseCommand, BadInputsGiveClearErrors) {
  const Files good = write("bad", cube());
  std::string out;
  const std::string base = "pose --model " + good.model.string() + " --image-points ";
  // image id missing from the model
  const Files stray = write("stray", cube(), true);
  EXPECT_EQ(run("pose --model " + stray.model.string() + " --image-points " + stray.image.string() +
                    " --intrinsics " + kIntrinsics,
                &out),
            2);
  EXPECT_NE(out.find("stray"), std::string::npos) << out;
  // fewer than 4 points
  const Files three = write("three", {{0, 0, 0}, {0.1, 0, 0}, {0, 0.1, 0}});
  EXPECT_EQ(run("pose --model " + three.model.string() + " --image-points " + three.image.string() +
                    " --intrinsics " + kIntrinsics,
                &out),
            2);
  EXPECT_NE(out.find("at least 4"), std::string::npos) << out;
  // collinear model: degenerate data
  const Files line = write("line", {{0, 0, 0}, {0.1, 0, 0}, {0.2, 0, 0}, {0.3, 0, 0}, {0.4, 0, 0}});
  EXPECT_EQ(run("pose --model " + line.model.string() + " --image-points " + line.image.string() +
                    " --intrinsics " + kIntrinsics + " --method paraperspective",
                &out),
            1);
  EXPECT_NE(out.find("collinear"), std::string::npos) << out;
  // OpenCV's methods as well (opencv-iterative exited 0 with a pose, review D15)
  EXPECT_EQ(run("pose --model " + line.model.string() + " --image-points " + line.image.string() +
                    " --intrinsics " + kIntrinsics + " --method opencv-iterative",
                &out),
            1);
  EXPECT_NE(out.find("collinear"), std::string::npos) << out;
  // bad intrinsics, bad method, missing file
  EXPECT_EQ(run(base + good.image.string() + " --intrinsics 800,800,320", &out), 2);
  EXPECT_NE(out.find("intrinsics"), std::string::npos);
  EXPECT_EQ(
      run(base + good.image.string() + " --intrinsics " + kIntrinsics + " --method posit", &out),
      2);
  EXPECT_EQ(run(base + "/nonexistent.csv --intrinsics " + kIntrinsics, &out), 2);
  EXPECT_NE(out.find("cannot open"), std::string::npos);
}

TEST(StudyPose, QuickRunWritesTables) {
  const fs::path dir = fs::temp_directory_path() / "hew_study_pose";
  fs::remove_all(dir);
  std::string out;
  ASSERT_EQ(run("study pose --quick --out " + dir.string(), &out), 0) << out;
  for (const char* name : {"pose_accuracy.csv", "pose_convergence.csv", "pose_coplanar.csv",
                           "pose_ambiguity.csv", "pose_iterations.csv", "pose_summary.md"})
    EXPECT_TRUE(fs::exists(dir / name)) << name;
  std::ifstream acc(dir / "pose_accuracy.csv");
  std::string header, line;
  std::getline(acc, header);
  EXPECT_EQ(header.rfind("object,noise,distance_ratio,method", 0), 0u);
  int rows = 0;
  bool sawPara = false;
  while (std::getline(acc, line)) {
    ++rows;
    // tetrahedron, σ = 1 px at 6×: paraperspective orientation error is finite and small
    if (line.rfind("tetrahedron,gauss-1px,6,paraperspective,", 0) == 0) {
      sawPara = true;
      std::stringstream ss(line);
      std::string f;
      std::vector<std::string> cols;
      while (std::getline(ss, f, ',')) cols.push_back(f);
      ASSERT_EQ(cols.size(), 11u);
      EXPECT_LT(std::stod(cols[6]), 5.0);
      EXPECT_GT(std::stod(cols[6]), 0.0);
    }
  }
  EXPECT_TRUE(sawPara);
  // 7 object/noise configurations × 13 distances × 9 methods (the raw-rows variant of §4.7)
  EXPECT_EQ(rows, 7 * 13 * 9);
  EXPECT_NE(out.find("| figure | thesis' claim | protocol | measured here | verdict |"),
            std::string::npos);
}

}  // namespace
