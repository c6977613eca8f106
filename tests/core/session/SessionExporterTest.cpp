// The one exporter of the CLI and the GUI: every format rendered from a session, read back where
// a reader exists, refused with a message where the session cannot satisfy it, and written
// atomically (nothing written when it is refused). easy_handeye's files both ways.
#include "RigidMatchers.h"
#include "geometry/Rotation.h"
#include "session/EasyHandEye.h"
#include "session/PoseCsv.h"
#include "session/SessionExporter.h"
#include "session/SessionJson.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

using namespace hew;
using namespace hew::session;
namespace fs = std::filesystem;

namespace {

fs::path tempDir(const std::string& name) {
  fs::path p = fs::temp_directory_path() / ("hew_exporter_test_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

geometry::Rigid3 randomRigid(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  const Eigen::Vector3d axis(u(rng), u(rng), u(rng));
  return {geometry::rotationFromAxisAngle(axis, M_PI * std::abs(u(rng))),
          Eigen::Vector3d(u(rng), u(rng), u(rng))};
}

std::string readAll(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A session of `n` samples with camera poses, and a result whose recommended method is
// maximum-likelihood with hand-eye `x` (a second method, tsai-lenz, with another transform).
Session solvedSession(handeye::Setup setup, const geometry::Rigid3& x, std::mt19937& rng,
                      int n = 4) {
  Session s;
  s.setup = setup;
  for (int i = 0; i < n; ++i) {
    Sample a;
    a.id = "s" + std::to_string(i);
    a.baseFromGripper = randomRigid(rng);
    SamplePose p;
    p.cameraFromTarget = randomRigid(rng);
    a.pose = p;
    a.state = SampleState::Detected;
    s.samples.push_back(a);
  }
  handeye::HandEyeReport r;
  r.setup = setup;
  handeye::MethodResult tsai;
  tsai.method = handeye::Method::TsaiLenz;
  tsai.setup = setup;
  tsai.ok = true;
  tsai.handEye = randomRigid(rng);
  handeye::MethodResult ml = tsai;
  ml.method = handeye::Method::MaximumLikelihood;
  ml.handEye = x;
  r.results = {tsai, ml};
  r.selected = 1;
  CalibrationResult c;
  c.report = r;
  s.result = c;
  camera::CameraIntrinsics k;
  k.fx = 600;
  k.fy = 610;
  k.cx = 320;
  k.cy = 240;
  k.width = 640;
  k.height = 480;
  s.camera = CameraInfo{k, "given", 0.0};
  return s;
}

ExportRequest request(ExportFormat f, const fs::path& out) {
  ExportRequest r;
  r.format = f;
  r.output = out.string();
  return r;
}

}  // namespace

TEST(SessionExporter, EveryTransformFormatCarriesTheRecommendedTransform) {
  std::mt19937 rng(3);
  const fs::path dir = tempDir("transform");
  for (const auto setup : {handeye::Setup::EyeInHand, handeye::Setup::EyeToHand}) {
    const geometry::Rigid3 x = randomRigid(rng);
    const Session s = solvedSession(setup, x, rng);
    const std::string key = handeye::frameNames(setup).handEye;
    const char* parent = setup == handeye::Setup::EyeInHand ? "tool0" : "base_link";

    auto yaml = exportSession(s, request(ExportFormat::OpenCvYaml, dir / "x.yaml"));
    ASSERT_TRUE(yaml.hasValue()) << yaml.status().toString();
    EXPECT_EQ(yaml->method, "maximum-likelihood");
    EXPECT_EQ(yaml->transformKey, key);
    auto back = readOpenCvYamlTransform((dir / "x.yaml").string(), key);
    ASSERT_TRUE(back.hasValue()) << back.status().toString();
    EXPECT_RIGID_NEAR(*back, x, 1e-9, 1e-12);
    EXPECT_NE(readAll(dir / "x.yaml").find("camera_matrix"), std::string::npos);

    FramePair f;
    for (const auto fmt : {ExportFormat::Ros2Launch, ExportFormat::Ros2Command}) {
      auto out = exportSession(s, request(fmt, dir / "ros2.txt"));
      ASSERT_TRUE(out.hasValue()) << out.status().toString();
      auto t = parseRos2StaticTransformArguments(readAll(dir / "ros2.txt"), &f);
      ASSERT_TRUE(t.hasValue()) << t.status().toString();
      EXPECT_RIGID_NEAR(*t, x, 1e-8, 1e-10);
      EXPECT_EQ(f.parent, parent);
      EXPECT_EQ(f.child, "camera_optical_frame");
    }
    EXPECT_NE(readAll(dir / "ros2.txt").find("ros2 run tf2_ros static_transform_publisher"),
              std::string::npos);

    ASSERT_TRUE(exportSession(s, request(ExportFormat::Ros1Launch, dir / "x.launch")).hasValue());
    auto ros1 = parseRosStaticTransformLaunch(readAll(dir / "x.launch"), &f);
    ASSERT_TRUE(ros1.hasValue());
    EXPECT_RIGID_NEAR(*ros1, x, 1e-8, 1e-10);

    ASSERT_TRUE(exportSession(s, request(ExportFormat::Urdf, dir / "x.urdf")).hasValue());
    auto urdf = parseUrdfJoint(readAll(dir / "x.urdf"), &f);
    ASSERT_TRUE(urdf.hasValue());
    EXPECT_RIGID_NEAR(*urdf, x, 1e-8, 1e-10);
    EXPECT_EQ(f.parent, parent);

    ASSERT_TRUE(exportSession(s, request(ExportFormat::EasyHandEye, dir / "x.calib")).hasValue());
    auto calib = readEasyHandEyeCalibration((dir / "x.calib").string());
    ASSERT_TRUE(calib.hasValue()) << calib.status().toString();
    EXPECT_EQ(calib->setup, setup);
    EXPECT_RIGID_NEAR(calib->handEye, x, 1e-9, 1e-12);

    auto json = exportSession(s, request(ExportFormat::Json, dir / "r.json"));
    ASSERT_TRUE(json.hasValue()) << json.status().toString();
    EXPECT_NE(readAll(dir / "r.json").find("maximum-likelihood"), std::string::npos);

    // Another method on request, with the frame names asked for.
    ExportRequest other = request(ExportFormat::Urdf, dir / "t.urdf");
    other.method = "tsai-lenz";
    other.parent = "flange";
    other.child = "cam/optical";
    auto t = exportSession(s, other);
    ASSERT_TRUE(t.hasValue()) << t.status().toString();
    EXPECT_EQ(t->method, "tsai-lenz");
    auto tu = parseUrdfJoint(readAll(dir / "t.urdf"), &f);
    ASSERT_TRUE(tu.hasValue());
    EXPECT_RIGID_NEAR(*tu, s.result->report->results[0].handEye, 1e-8, 1e-10);
    EXPECT_EQ(f.parent, "flange");
    EXPECT_EQ(f.child, "cam/optical");
  }
}

TEST(SessionExporter, SampleFormatsRoundTrip) {
  std::mt19937 rng(5);
  const fs::path dir = tempDir("samples");
  for (const auto setup : {handeye::Setup::EyeInHand, handeye::Setup::EyeToHand}) {
    Session s = solvedSession(setup, randomRigid(rng), rng, 6);
    s.samples[2].state = SampleState::Excluded;  // not exported

    ASSERT_TRUE(
        exportSession(s, request(ExportFormat::EasyHandEyeSamples, dir / "x.samples")).hasValue());
    auto e = importEasyHandEyeSamples((dir / "x.samples").string());
    ASSERT_TRUE(e.hasValue()) << e.status().toString();
    EXPECT_EQ(e->setup, setup);
    ASSERT_EQ(e->samples.size(), 5u);
    EXPECT_RIGID_NEAR(e->samples[2].baseFromGripper, s.samples[3].baseFromGripper, 1e-9, 1e-12);
    EXPECT_RIGID_NEAR(e->samples[2].pose->cameraFromTarget, s.samples[3].pose->cameraFromTarget,
                      1e-9, 1e-12);

    auto csv = exportSession(s, request(ExportFormat::PoseCsv, dir / "cam.csv"));
    ASSERT_TRUE(csv.hasValue());
    ASSERT_EQ(csv->files.size(), 2u);
    EXPECT_EQ(csv->files[1].path, (dir / "cam_robot.csv").string());
    auto robot = readPoseCsv((dir / "cam_robot.csv").string(), "robot");
    ASSERT_TRUE(robot.hasValue());
    ASSERT_EQ(robot->size(), 5u);
    EXPECT_EQ((*robot)[2].id, "s3");

    ASSERT_TRUE(exportSession(s, request(ExportFormat::ProjectionCsv, dir / "m.csv")).hasValue());
    auto m = readProjectionCsv((dir / "m.csv").string());
    ASSERT_TRUE(m.hasValue());
    EXPECT_EQ(m->size(), 5u);
    ASSERT_TRUE(exportSession(s, request(ExportFormat::MoveItSamples, dir / "m.json")).hasValue());
  }
}

TEST(SessionExporter, RefusesWhatTheSessionCannotGiveAndWritesNothing) {
  std::mt19937 rng(7);
  const fs::path dir = tempDir("refuse");
  Session s = solvedSession(handeye::Setup::EyeInHand, randomRigid(rng), rng);
  auto refused = [&](ExportRequest r, const std::string& words) {
    auto out = exportSession(s, r);
    ASSERT_FALSE(out.hasValue());
    EXPECT_NE(out.status().message().find(words), std::string::npos) << out.status().message();
    EXPECT_FALSE(fs::exists(r.output)) << r.output;
  };
  ExportRequest bogus = request(ExportFormat::Urdf, dir / "a.urdf");
  bogus.method = "bogus";
  refused(bogus, "no method 'bogus'");
  ExportRequest noRefinement = request(ExportFormat::Urdf, dir / "b.urdf");
  noRefinement.method = "refinement";
  refused(noRefinement, "no image refinement");
  ExportRequest quote = request(ExportFormat::Ros2Launch, dir / "c.launch.py");
  quote.parent = "tool0'); import os; ('";
  refused(quote, "not a ROS frame name");
  ExportRequest option = request(ExportFormat::Ros2Command, dir / "d.txt");
  option.child = "--x";
  refused(option, "not a ROS frame name");

  Session unsolved = s;
  unsolved.result.reset();
  auto none = exportSession(unsolved, request(ExportFormat::Ros2Launch, dir / "e.launch.py"));
  ASSERT_FALSE(none.hasValue());
  EXPECT_NE(none.status().message().find("no result yet"), std::string::npos);
  // The samples formats need no result.
  EXPECT_TRUE(exportSession(unsolved, request(ExportFormat::PoseCsv, dir / "p.csv")).hasValue());
  unsolved.camera.reset();
  auto noK = exportSession(unsolved, request(ExportFormat::ProjectionCsv, dir / "m.csv"));
  ASSERT_FALSE(noK.hasValue());
  EXPECT_NE(noK.status().message().find("intrinsics"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "m_robot.csv"));

  // A failed method is named.
  s.result->report->results[0].ok = false;
  s.result->report->results[0].error = "degenerate motions";
  ExportRequest failed = request(ExportFormat::Urdf, dir / "f.urdf");
  failed.method = "tsai-lenz";
  refused(failed, "degenerate motions");
}

TEST(SessionExporter, FormatNamesAreUniqueAndTheOldRosNameStillWorks) {
  std::set<std::string> names;
  for (const auto& f : exportFormats()) {
    EXPECT_TRUE(names.insert(f.name).second) << f.name;
    EXPECT_EQ(exportFormatFromName(f.name), f.format);
    EXPECT_EQ(exportFormatInfo(f.format).name, std::string(f.name));
  }
  EXPECT_EQ(exportFormatFromName("ros-launch"), ExportFormat::Ros1Launch);
  EXPECT_FALSE(exportFormatFromName("yaml").has_value());
}

// easy_handeye2's own files (the layout of its test data) and easy_handeye's ROS 1 calibration.
TEST(EasyHandEye, ReadsBothGenerationsAndNamesTheLineOfAnError) {
  const fs::path dir = tempDir("easy");
  std::ofstream(dir / "ros2.calib")
      << "parameters:\n  name: demo\n  calibration_type: eye_in_hand\n"
         "  robot_base_frame: panda_link0\n"
         "  robot_effector_frame: panda_link8\n"
         "  tracking_base_frame: cam\n  tracking_marker_frame: m\n"
         "transform:\n  translation:\n    x: 0.12\n    y: 0.21\n"
         "    z: 0.13\n  rotation:\n    x: 0\n    y: 0\n"
         "    z: 0.7071067811865476\n    w: 0.7071067811865476\n";
  auto c = readEasyHandEyeCalibration((dir / "ros2.calib").string());
  ASSERT_TRUE(c.hasValue()) << c.status().toString();
  EXPECT_EQ(c->setup, handeye::Setup::EyeInHand);
  EXPECT_EQ(c->frames.robotEffector, "panda_link8");
  EXPECT_EQ(c->frames.trackingBase, "cam");
  EXPECT_NEAR(c->handEye.translation().y(), 0.21, 1e-15);
  EXPECT_NEAR(geometry::rotationAngle(c->handEye.rotation()), M_PI / 2, 1e-12);

  std::ofstream(dir / "ros1.yaml") << "parameters:\n  eye_on_hand: false\n"
                                      "  robot_base_frame: base\n  tracking_base_frame: kinect\n"
                                      "transformation:\n  x: 1\n  y: 2\n  z: 3\n"
                                      "  qx: 0\n  qy: 0\n  qz: 0\n  qw: 1\n";
  auto r1 = readEasyHandEyeCalibration((dir / "ros1.yaml").string());
  ASSERT_TRUE(r1.hasValue()) << r1.status().toString();
  EXPECT_EQ(r1->setup, handeye::Setup::EyeToHand);
  EXPECT_EQ(r1->frames.robotBase, "base");
  EXPECT_NEAR(r1->handEye.translation().z(), 3, 0);

  std::ofstream(dir / "bad.calib") << "parameters:\n  calibration_type: eye_in_hand\n"
                                      "transform:\n  translation:\n    x: 0.1\n    y: nope\n"
                                      "    z: 0\n  rotation: {x: 0, y: 0, z: 0, w: 1}\n";
  auto bad = readEasyHandEyeCalibration((dir / "bad.calib").string());
  ASSERT_FALSE(bad.hasValue());
  EXPECT_NE(bad.status().message().find("bad.calib"), std::string::npos);
  EXPECT_NE(bad.status().message().find("line 6"), std::string::npos) << bad.status().message();

  std::ofstream(dir / "norm.calib") << "parameters:\n  calibration_type: eye_on_base\n"
                                       "transform:\n  translation: {x: 0, y: 0, z: 0}\n"
                                       "  rotation: {x: 0, y: 0, z: 0, w: 2}\n";
  auto norm = readEasyHandEyeCalibration((dir / "norm.calib").string());
  ASSERT_FALSE(norm.hasValue());
  EXPECT_NE(norm.status().message().find("unit quaternion"), std::string::npos);
  EXPECT_NE(norm.status().message().find("norm.calib:5"), std::string::npos)
      << norm.status().message();

  EXPECT_FALSE(readEasyHandEyeCalibration((dir / "missing.calib").string()).hasValue());
}

TEST(EasyHandEye, SamplesTakeTheCallersSetupOnlyWhenTheFileIsSilent) {
  const fs::path dir = tempDir("setup");
  const std::string sample =
      "- robot:\n    translation: {x: 0.3, y: 0, z: 0.6}\n"
      "    rotation: {x: 1, y: 0, z: 0, w: 0}\n"
      "  tracking:\n    translation: {x: 0, y: 0, z: 0.5}\n"
      "    rotation: {x: 0, y: 0, z: 0, w: 1}\n";
  std::ofstream(dir / "silent.samples") << "parameters:\n  calibration_type: ''\nsamples:\n"
                                        << sample;
  auto eih = importEasyHandEyeSamples((dir / "silent.samples").string());
  ASSERT_TRUE(eih.hasValue()) << eih.status().toString();
  EXPECT_EQ(eih->setup, handeye::Setup::EyeInHand);
  EXPECT_NEAR(eih->samples[0].baseFromGripper.translation().x(), 0.3, 1e-15);
  auto eth = importEasyHandEyeSamples((dir / "silent.samples").string(), handeye::Setup::EyeToHand);
  ASSERT_TRUE(eth.hasValue());
  // Eye-on-base, easy_handeye2's robot transform is effector_from_base.
  EXPECT_RIGID_NEAR(eth->samples[0].baseFromGripper, eih->samples[0].baseFromGripper.inverse(),
                    1e-12, 1e-12);

  std::ofstream(dir / "eob.samples") << "parameters:\n  calibration_type: eye_on_base\nsamples:\n"
                                     << sample;
  auto clash = importEasyHandEyeSamples((dir / "eob.samples").string(), handeye::Setup::EyeInHand);
  ASSERT_FALSE(clash.hasValue());
  EXPECT_NE(clash.status().message().find("eye_on_base"), std::string::npos);

  std::ofstream(dir / "short.samples")
      << "samples:\n- robot:\n    translation: {x: 0, y: 0, z: 0}\n";
  auto shortOne = importEasyHandEyeSamples((dir / "short.samples").string());
  ASSERT_FALSE(shortOne.hasValue());
  EXPECT_NE(shortOne.status().message().find("short.samples:2"), std::string::npos)
      << shortOne.status().message();
}

TEST(EasyHandEye, AnAttachedCalibrationGivesTheFramesAndIsComparedWithTheSolve) {
  std::mt19937 rng(11);
  const geometry::Rigid3 x = randomRigid(rng);
  Session s = solvedSession(handeye::Setup::EyeInHand, x, rng);
  EasyHandEyeCalibration c;
  c.setup = handeye::Setup::EyeInHand;
  c.frames.robotEffector = "panda_hand";
  c.frames.trackingBase = "rgb_optical";
  c.handEye = geometry::Rigid3(x.rotation(), x.translation() + Eigen::Vector3d(0.003, 0, 0.004));
  ASSERT_TRUE(attachCalibration(s, c, "old.calib").isOk());
  const std::string text = compareWithAttached(s, *s.result);
  EXPECT_NE(text.find("0.000° / 5.00 mm"), std::string::npos) << text;
  EXPECT_NE(text.find("old.calib"), std::string::npos) << text;

  // Kept through a save and a load; the exporters' default frames are the imported ones.
  const fs::path dir = tempDir("attached");
  ASSERT_TRUE(saveSession((dir / "s.json").string(), s).isOk());
  auto back = loadSession((dir / "s.json").string());
  ASSERT_TRUE(back.hasValue()) << back.status().toString();
  ASSERT_TRUE(attachedCalibration(*back).has_value());
  const FramePair f = exportFrames(*back, ExportRequest());
  EXPECT_EQ(f.parent, "panda_hand");
  EXPECT_EQ(f.child, "rgb_optical");

  c.setup = handeye::Setup::EyeToHand;
  EXPECT_FALSE(attachCalibration(s, c, "other.calib").isOk());
}
