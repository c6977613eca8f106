// The headless report (label e2e): handeye-workbench --headless (the `report` command) with
// DISPLAY unset writes
// result.json, report.html and PNG figures through the EGL software renderer, and its exit
// code says pass (0), threshold exceeded / degenerate (1) or bad input (2).
#include "SyntheticSamples.h"

#include <QImage>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace hew;

namespace {

struct RunResult {
  int code = -1;
  std::string output;
};

// Runs the executable with no display at all (and no Qt platform override); `env` is put
// before it ("VAR=value ...").
RunResult runWithoutDisplay(const std::string& args, const std::string& env = {}) {
  const std::string cmd = "env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM " + env + " " +
                          std::string(HEW_WORKBENCH_EXE) + " " + args + " 2>&1";
  RunResult r;
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) return r;
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), buf.size(), p) != nullptr) r.output += buf.data();
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

RunResult runHeadless(const std::string& args) { return runWithoutDisplay("--headless " + args); }

fs::path tempDir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("hew-headless-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

fs::path writeSession(const fs::path& dir, const testdata::SyntheticOptions& o) {
  testdata::writePoseCsv(testdata::syntheticSamples(o), (dir / "robot_poses.csv").string(),
                         (dir / "camera_poses.csv").string());
  return dir;
}

nlohmann::json readJson(const fs::path& p) {
  std::ifstream f(p);
  return nlohmann::json::parse(f, nullptr, false);
}

TEST(HeadlessReport, CleanSessionPassesAndWritesEveryFile) {
  const fs::path dir = tempDir("clean");
  testdata::SyntheticOptions o;
  o.corrupted = {};
  const fs::path session =
      writeSession(dir / "session", (fs::create_directories(dir / "session"), o));
  const fs::path report = dir / "report";
  const RunResult r = runHeadless(
      session.string() + " --report " + report.string() +
      " --max-rotation-residual-deg 0.5 --max-translation-residual-mm 2 --figure-size 640x400");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("PASS"), std::string::npos) << r.output;
  // Nothing from VTK or GLEW reaches the user.
  EXPECT_EQ(r.output.find("GLEW"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("vtk"), std::string::npos) << r.output;
  const auto j = readJson(report / "result.json");
  ASSERT_FALSE(j.is_discarded());
  EXPECT_TRUE(j.value("passed", false));
  EXPECT_TRUE(j.contains("results"));
  for (const char* png : {"scene.png", "residuals.png", "invariants.png", "solvers.png"}) {
    QImage image(QString::fromStdString((report / png).string()));
    ASSERT_FALSE(image.isNull()) << png;
    EXPECT_EQ(image.width(), 640) << png;
    // Not blank: the figure has many distinct colours.
    std::set<QRgb> colours;
    for (int y = 0; y < image.height(); y += 7)
      for (int x = 0; x < image.width(); x += 7) colours.insert(image.pixel(x, y));
    EXPECT_GT(colours.size(), 20u) << png;
  }
  std::ifstream html(report / "report.html");
  std::stringstream ss;
  ss << html.rdbuf();
  EXPECT_NE(ss.str().find("PASS"), std::string::npos);
  EXPECT_NE(ss.str().find("scene.png"), std::string::npos);
  EXPECT_NE(ss.str().find("gripper_from_camera"), std::string::npos);
  // The renderer the figures were drawn with (README "Rendering"), in the HTML and the JSON.
  const std::string renderer = j.value("gl_renderer", std::string());
  EXPECT_NE(renderer.find(" via EGL surfaceless"), std::string::npos) << j.dump();
  EXPECT_GT(renderer.size(), std::string(" via EGL surfaceless").size()) << renderer;
  EXPECT_NE(ss.str().find("Figures drawn by the GL renderer: " + renderer), std::string::npos);
}

// `--version` names the GL renderer (the same EGL surfaceless context as the figures), with no
// display; the report's line is the same string.
TEST(HeadlessReport, VersionNamesTheGlRenderer) {
  const RunResult r = runWithoutDisplay("--version");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output.rfind("handeye-workbench 0.1.0\n", 0), 0u) << r.output;
  EXPECT_NE(r.output.find("\nGL renderer: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(" via EGL surfaceless"), std::string::npos) << r.output;
}

// Without a usable EGL (libglvnd finds no vendor library here), `--version` says so in words
// and still exits 0; `report` writes its files without figures and says why.
TEST(HeadlessReport, VersionSaysWhenThereIsNoGlRenderer) {
  const std::string noEgl = "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json";
  const RunResult r = runWithoutDisplay("--version", noEgl);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("GL renderer: unavailable: "), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("via EGL surfaceless"), std::string::npos) << r.output;
}

// The two corrupted samples are outliers: excluded automatically, named with their reason and
// in the retakes; the rest passes (never silently dropped).
TEST(HeadlessReport, CorruptedSamplesAreExcludedAndNamed) {
  const fs::path dir = tempDir("corrupt");
  fs::create_directories(dir / "session");
  const fs::path session = writeSession(dir / "session", testdata::SyntheticOptions{});
  const RunResult r = runHeadless(session.string() + " --report " + (dir / "report").string() +
                                  " --figure-size 320x240");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("excluded automatically s05"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("excluded automatically s12"), std::string::npos) << r.output;
  const auto j = readJson(dir / "report" / "result.json");
  ASSERT_FALSE(j.is_discarded());
  EXPECT_TRUE(j.value("passed", false));
  EXPECT_EQ(j["verdict"]["outliers"].size(), 2u) << j["verdict"].dump();
  std::set<std::string> flagged;
  for (const auto& e : j["samples"])
    if (e.value("verdict", std::string()) != "good") flagged.insert(e["id"].get<std::string>());
  EXPECT_TRUE(flagged.count("s05")) << j["samples"].dump();
  EXPECT_TRUE(flagged.count("s12")) << j["samples"].dump();
  EXPECT_FALSE(flagged.count("s01")) << j["samples"].dump();
  EXPECT_EQ(j["verdict"]["retakes"].size(), 2u) << j["verdict"].dump();
}

TEST(HeadlessReport, ThresholdDecidesTheExitCode) {
  const fs::path dir = tempDir("threshold");
  fs::create_directories(dir / "session");
  testdata::SyntheticOptions o;
  o.corrupted = {};
  const fs::path session = writeSession(dir / "session", o);
  EXPECT_EQ(runHeadless(session.string() +
                        " --max-rotation-residual-deg 5 --max-translation-residual-mm 50")
                .code,
            0);
  EXPECT_EQ(runHeadless(session.string() + " --max-rotation-residual-deg 0.0001").code, 1);
}

TEST(HeadlessReport, DegenerateDataExitsOne) {
  const fs::path dir = tempDir("degenerate");
  std::vector<handeye::PoseSample> samples;
  for (int i = 0; i < 6; ++i) {
    handeye::PoseSample s;
    s.id = "p" + std::to_string(i);
    s.baseFromGripper =
        geometry::Rigid3(geometry::rotationFromAxisAngle(Eigen::Vector3d::UnitZ(), 0.3 * i),
                         Eigen::Vector3d(0.5, 0.1 * i, 0.4));
    s.cameraFromTarget = (s.baseFromGripper * testdata::trueGripperFromCamera()).inverse() *
                         testdata::trueBaseFromTarget();
    samples.push_back(s);
  }
  testdata::writePoseCsv(samples, (dir / "robot_poses.csv").string(),
                         (dir / "camera_poses.csv").string());
  const RunResult r = runHeadless(dir.string() + " --report " + (dir / "report").string());
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("degenerate"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(dir / "report" / "result.json"));
}

TEST(HeadlessReport, BadInputExitsTwoWithAMessage) {
  const RunResult missing = runHeadless("/nonexistent/session");
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.output.find("no such file"), std::string::npos) << missing.output;
  const RunResult badOption = runHeadless("x --max-rotation-residual-deg -3");
  EXPECT_EQ(badOption.code, 2);
  EXPECT_NE(badOption.output.find("positive"), std::string::npos) << badOption.output;
  const fs::path dir = tempDir("badcsv");
  std::ofstream(dir / "robot_poses.csv") << "id,tx,ty,tz,qx,qy,qz,qw\np1,0,0,0,0,0,0,7\n";
  std::ofstream(dir / "camera_poses.csv") << "id,tx,ty,tz,qx,qy,qz,qw\np1,0,0,0,0,0,0,1\n";
  const RunResult badCsv = runHeadless(dir.string());
  EXPECT_EQ(badCsv.code, 2) << badCsv.output;
}

TEST(HeadlessReport, SampleSessionRuns) {
  const fs::path dir = tempDir("sample");
  const RunResult r = runHeadless(
      std::string(HEW_SOURCE_DIR) + "/projects/sample-eye-in-hand --report " +
      (dir / "r").string() +
      " --max-rotation-residual-deg 5 --max-translation-residual-mm 50 --figure-size 400x300");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir / "r" / "report.html"));
}

}  // namespace
