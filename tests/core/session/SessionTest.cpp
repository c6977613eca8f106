// The session file (round trip, migration, refusals, atomic save), importers and exporters
// (each with a round trip), and the pipeline's pairing under failed detections.
#include "geometry/Rotation.h"
#include "session/PoseCsv.h"
#include "session/SessionExport.h"
#include "session/SessionImport.h"
#include "session/SessionJson.h"
#include "session/SessionPipeline.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

using namespace hew;
using namespace hew::session;
namespace fs = std::filesystem;

namespace {

fs::path tempDir(const std::string& name) {
  fs::path p = fs::temp_directory_path() / ("hew_session_test_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

geometry::Rigid3 randomRigid(std::mt19937& rng, double angle = -1) {
  std::uniform_real_distribution<double> u(-1, 1);
  const Eigen::Vector3d axis(u(rng), u(rng), u(rng));
  const double a = angle >= 0 ? angle : M_PI * std::abs(u(rng));
  return {geometry::rotationFromAxisAngle(axis, a), Eigen::Vector3d(u(rng), u(rng), u(rng))};
}

void expectNear(const geometry::Rigid3& a, const geometry::Rigid3& b, double tol) {
  EXPECT_LE((a.matrix() - b.matrix()).cwiseAbs().maxCoeff(), tol);
}

const std::string kVisp = std::string(HEW_DATASETS_DIR) + "/visp-franka-eye-in-hand";

targets::TargetSpec vispBoard() {
  targets::TargetSpec t;
  t.rows = 6;
  t.cols = 9;
  t.squareSize = 0.0236;
  return t;
}

}  // namespace

TEST(SessionJson, RoundTripKeepsEverything) {
  std::mt19937 rng(1);
  Session s;
  s.setup = handeye::Setup::EyeToHand;
  targets::TargetSpec t;
  t.type = targets::TargetType::Charuco;
  t.rows = 6;
  t.cols = 8;
  t.squareSize = 0.03;
  t.markerSize = 0.022;
  t.dictionary = "DICT_5X5_100";
  t.legacyCharuco = true;
  s.target = t;
  camera::CameraIntrinsics c;
  c.width = 640;
  c.height = 480;
  c.fx = 600;
  c.fy = 601;
  c.cx = 320;
  c.cy = 240;
  c.model = camera::DistortionModel::RadialTangential;
  c.distortion = {0.1, -0.2, 0.001, 0.002, 0.05};
  s.camera = CameraInfo{c, "calibrated", 0.21};
  for (int i = 0; i < 5; ++i) {
    Sample x;
    x.id = "s" + std::to_string(i);
    x.image = "images/" + x.id + ".png";
    x.baseFromGripper = randomRigid(rng, i == 0 ? M_PI : -1);
    x.state = i == 3 ? SampleState::Excluded : SampleState::Detected;
    if (i == 3) x.reason = "blurred";
    targets::TargetDetection d;
    d.found = true;
    d.detector = "charuco";
    d.imageWidth = 640;
    d.imageHeight = 480;
    d.pointIds = {0, 5, 7};
    d.imagePoints = {{1.25, 2.5}, {100.125, 200.0625}, {3, 4}};
    x.detection = d;
    SamplePose p;
    p.cameraFromTarget = randomRigid(rng);
    p.reprojectionRmsPx = 0.3;
    p.ambiguous = i == 2;
    p.residualsPx = {{0.1, -0.1}, {0.2, 0.0}, {0, 0.3}};
    x.pose = p;
    s.samples.push_back(x);
  }
  CalibrationResult failed;  // a result is kept even when the solve could not run
  failed.degenerate = true;
  failed.solveError = "only 2 samples";
  s.result = failed;
  const fs::path dir = tempDir("roundtrip");
  const std::string path = (dir / "s.json").string();
  ASSERT_TRUE(saveSession(path, s).isOk());
  EXPECT_FALSE(fs::exists(dir / ".s.json.tmp"));
  auto back = loadSession(path);
  ASSERT_TRUE(back.hasValue()) << back.status().toString();
  EXPECT_EQ(back->setup, s.setup);
  EXPECT_EQ(back->target->legacyCharuco, true);
  EXPECT_EQ(back->target->dictionary, "DICT_5X5_100");
  EXPECT_EQ(back->camera->intrinsics.distortion, c.distortion);
  EXPECT_EQ(back->camera->source, "calibrated");
  ASSERT_EQ(back->samples.size(), 5u);
  for (size_t i = 0; i < 5; ++i) {
    const auto& a = s.samples[i];
    const auto& b = back->samples[i];
    EXPECT_EQ(a.id, b.id);
    EXPECT_EQ(a.image, b.image);
    EXPECT_EQ(a.state, b.state);
    EXPECT_EQ(a.reason, b.reason);
    expectNear(a.baseFromGripper, b.baseFromGripper, 1e-12);
    expectNear(a.pose->cameraFromTarget, b.pose->cameraFromTarget, 1e-12);
    EXPECT_EQ(a.detection->pointIds, b.detection->pointIds);
    EXPECT_EQ(a.detection->imagePoints, b.detection->imagePoints);
    EXPECT_EQ(b.detection->objectPoints.size(), 3u);  // rebuilt from the layout
    EXPECT_EQ(a.pose->ambiguous, b.pose->ambiguous);
    EXPECT_EQ(a.pose->residualsPx, b.pose->residualsPx);
  }
  ASSERT_TRUE(back->result.has_value());
  EXPECT_EQ(back->result->solveError, "only 2 samples");
  EXPECT_TRUE(back->result->degenerate);
  // Saving what was loaded gives the same file.
  const std::string again = (dir / "again.json").string();
  ASSERT_TRUE(saveSession(again, *back).isOk());
  std::ifstream f1(path), f2(again);
  const bool same = std::string(std::istreambuf_iterator<char>(f1), {}) ==
                    std::string(std::istreambuf_iterator<char>(f2), {});
  EXPECT_TRUE(same);
}

TEST(SessionJson, MigratesSchemaZeroAndRefusesBadFiles) {
  nlohmann::json v0 = {
      {"mode", "eye-to-hand"},
      {"samples",
       {{{"id", "a"}, {"image", "a.png"}, {"robot_pose", {0.1, 0.2, 0.3, 0, 0, 0, 1}}}}}};
  auto s = sessionFromJson(v0);
  ASSERT_TRUE(s.hasValue()) << s.status().toString();
  EXPECT_EQ(s->setup, handeye::Setup::EyeToHand);
  EXPECT_NEAR(s->samples[0].baseFromGripper.translation().y(), 0.2, 1e-15);
  EXPECT_EQ(sessionToJson(*s)["schema_version"], kSessionSchemaVersion);
  nlohmann::json future = {{"format", "handeye-workbench-session"}, {"schema_version", 99}};
  auto f = sessionFromJson(future);
  ASSERT_FALSE(f.hasValue());
  EXPECT_NE(f.status().message().find("newer"), std::string::npos);
  nlohmann::json dup = {{"schema_version", 1},
                        {"samples",
                         {{{"id", "a"}, {"base_from_gripper", rigidToJson16({})}},
                          {{"id", "a"}, {"base_from_gripper", rigidToJson16({})}}}}};
  EXPECT_FALSE(sessionFromJson(dup).hasValue());
  nlohmann::json notRigid = {
      {"schema_version", 1},
      {"samples", {{{"id", "a"}, {"base_from_gripper", std::vector<double>(16, 1.0)}}}}};
  EXPECT_FALSE(sessionFromJson(notRigid).hasValue());
  const fs::path dir = tempDir("bad");
  std::ofstream(dir / "broken.json") << "{ \"samples\": [ ";
  auto broken = loadSession((dir / "broken.json").string());
  ASSERT_FALSE(broken.hasValue());
  EXPECT_NE(broken.status().message().find("not valid JSON"), std::string::npos);
  EXPECT_FALSE(loadSession((dir / "missing.json").string()).hasValue());
}

TEST(SessionImport, VispFolder) {
  const fs::path dir = tempDir("visp");
  const std::string path = (dir / "visp.json").string();
  auto s = importVispFolder(kVisp, path, handeye::Setup::EyeInHand, vispBoard());
  ASSERT_TRUE(s.hasValue()) << s.status().toString();
  ASSERT_EQ(s->samples.size(), 8u);
  EXPECT_EQ(s->samples[0].id, "1");
  ASSERT_TRUE(s->camera.has_value());
  EXPECT_NEAR(s->camera->intrinsics.fx, 607.5931396484375, 1e-9);
  // franka_pose_rPe_1.yaml: t = (0.335091, -0.0321497, 0.30857), θu = (-3.01226, 0.0236777,
  // -0.451343)
  EXPECT_NEAR(s->samples[0].baseFromGripper.translation().x(), 0.335091, 1e-12);
  const Eigen::Vector3d tu =
      geometry::rotationVectorFromRotation(s->samples[0].baseFromGripper.rotation());
  EXPECT_NEAR((tu - Eigen::Vector3d(-3.01226, 0.0236777, -0.451343)).norm(), 0, 1e-9);
  EXPECT_TRUE(fs::exists(resolveImage(s->samples[0].image, path)));
  EXPECT_FALSE(fs::path(s->samples[0].image).is_absolute());
  // Round trip through the session file.
  ASSERT_TRUE(saveSession(path, *s).isOk());
  auto back = loadSession(path);
  ASSERT_TRUE(back.hasValue());
  for (size_t i = 0; i < 8; ++i)
    expectNear(back->samples[i].baseFromGripper, s->samples[i].baseFromGripper, 1e-12);
  EXPECT_FALSE(
      importVispFolder((dir / "nowhere").string(), path, handeye::Setup::EyeInHand, vispBoard())
          .hasValue());
}

TEST(SessionImport, CsvRoundTrip) {
  std::mt19937 rng(5);
  std::vector<IdentifiedPose> robot, cam;
  for (int i = 0; i < 6; ++i) {
    robot.push_back({"p" + std::to_string(i), randomRigid(rng, i == 1 ? M_PI - 1e-9 : -1)});
    if (i != 4) cam.push_back({"p" + std::to_string(i), randomRigid(rng)});
  }
  const fs::path dir = tempDir("csv");
  ASSERT_TRUE(writePoseCsv((dir / "r.csv").string(), robot).isOk());
  ASSERT_TRUE(writePoseCsv((dir / "c.csv").string(), cam).isOk());
  CsvImport in;
  in.robotPoses = (dir / "r.csv").string();
  in.cameraPoses = (dir / "c.csv").string();
  auto s = importCsv(in, (dir / "s.json").string());
  ASSERT_TRUE(s.hasValue()) << s.status().toString();
  ASSERT_EQ(s->samples.size(), 6u);
  for (int i = 0; i < 6; ++i) {
    expectNear(s->samples[i].baseFromGripper, robot[i].pose, 1e-12);
    if (i == 4) {
      EXPECT_EQ(s->samples[i].state, SampleState::Rejected);  // keeps its place
    } else {
      ASSERT_TRUE(s->samples[i].pose.has_value());
      expectNear(s->samples[i].pose->cameraFromTarget, cam[i < 4 ? i : i - 1].pose, 1e-12);
    }
  }
  const auto samples = poseSamples(*s);
  ASSERT_EQ(samples.size(), 5u);
  EXPECT_EQ(samples[4].id, "p5");
  std::ofstream(dir / "bad.csv") << "id,tx,ty,tz,qx,qy,qz,qw\na,1,2,3,0,0,0\n";
  in.cameraPoses = (dir / "bad.csv").string();
  EXPECT_FALSE(importCsv(in, (dir / "s.json").string()).hasValue());
}

TEST(SessionExport, MoveItRoundTrip) {
  std::mt19937 rng(9);
  Session s;
  for (int i = 0; i < 4; ++i) {
    Sample x;
    x.id = std::to_string(i + 1);
    x.baseFromGripper = randomRigid(rng);
    x.state = SampleState::Detected;
    x.pose = SamplePose{randomRigid(rng), "given"};
    s.samples.push_back(x);
  }
  const fs::path dir = tempDir("moveit");
  ASSERT_TRUE(exportMoveItSamples((dir / "m.json").string(), s).isOk());
  auto back = importMoveItSamples((dir / "m.json").string(), handeye::Setup::EyeInHand);
  ASSERT_TRUE(back.hasValue()) << back.status().toString();
  ASSERT_EQ(back->samples.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    expectNear(back->samples[i].baseFromGripper, s.samples[i].baseFromGripper, 1e-12);
    expectNear(back->samples[i].pose->cameraFromTarget, s.samples[i].pose->cameraFromTarget, 1e-12);
  }
  // MoveIt's YAML form with nested 4x4 rows reads too.
  std::ofstream(dir / "m.yaml")
      << "- effector_wrt_world: [[1,0,0,0.1],[0,1,0,0.2],[0,0,1,0.3],[0,0,0,1]]\n"
         "  object_wrt_sensor: [1,0,0,0, 0,1,0,0, 0,0,1,0.5, 0,0,0,1]\n";
  auto y = importMoveItSamples((dir / "m.yaml").string(), handeye::Setup::EyeToHand);
  ASSERT_TRUE(y.hasValue()) << y.status().toString();
  EXPECT_NEAR(y->samples[0].baseFromGripper.translation().z(), 0.3, 1e-15);
  std::ofstream(dir / "bad.yaml") << "- effector_wrt_world: [1, 2, 3]\n";
  EXPECT_FALSE(
      importMoveItSamples((dir / "bad.yaml").string(), handeye::Setup::EyeInHand).hasValue());
}

// Property round trips over random transforms, including rotations by 0, 1e-9, π − 1e-9, π.
TEST(SessionExport, OpenCvRosUrdfRoundTrips) {
  std::mt19937 rng(13);
  const fs::path dir = tempDir("export");
  std::vector<double> angles = {0.0, 1e-9, M_PI - 1e-9, M_PI};
  for (int i = 0; i < 300; ++i) angles.push_back(-1);
  for (double a : angles) {
    const geometry::Rigid3 t = randomRigid(rng, a);
    FramePair f{"tool0", "camera_link"};
    auto ros = parseRosStaticTransformLaunch(rosStaticTransformLaunch(t, f));
    ASSERT_TRUE(ros.hasValue());
    expectNear(*ros, t, 1e-10);
    FramePair g;
    auto urdf = parseUrdfJoint(urdfJoint(t, f), &g);
    ASSERT_TRUE(urdf.hasValue());
    expectNear(*urdf, t, 1e-9);
    EXPECT_EQ(g.parent, "tool0");
    EXPECT_EQ(g.child, "camera_link");
  }
  const geometry::Rigid3 t = randomRigid(rng);
  ASSERT_TRUE(exportOpenCvYaml((dir / "x.yaml").string(), "gripper_from_camera", t).isOk());
  auto back = readOpenCvYamlTransform((dir / "x.yaml").string(), "gripper_from_camera");
  ASSERT_TRUE(back.hasValue()) << back.status().toString();
  expectNear(*back, t, 1e-12);
  EXPECT_FALSE(parseUrdfJoint("<joint/>").hasValue());
  EXPECT_FALSE(parseRosStaticTransformLaunch("<launch/>").hasValue());
}

// A missing or corrupt image rejects its sample and leaves the others paired as they were.
TEST(SessionPipeline, FailedDetectionsKeepThePairing) {
  const fs::path dir = tempDir("pairing");
  for (int i = 1; i <= 8; ++i) {
    if (i == 3) continue;  // missing image
    fs::copy_file(kVisp + "/franka_image-" + std::to_string(i) + ".png",
                  dir / ("franka_image-" + std::to_string(i) + ".png"));
    fs::copy_file(kVisp + "/franka_pose_rPe_" + std::to_string(i) + ".yaml",
                  dir / ("franka_pose_rPe_" + std::to_string(i) + ".yaml"));
  }
  fs::copy_file(kVisp + "/franka_pose_rPe_3.yaml", dir / "franka_pose_rPe_3.yaml");
  std::ofstream(dir / "franka_image-3.png") << "garbage";  // corrupt
  fs::copy_file(kVisp + "/franka_camera.xml", dir / "franka_camera.xml");
  const std::string path = (dir / "s.json").string();
  auto s = importVispFolder(dir.string(), path, handeye::Setup::EyeInHand, vispBoard());
  ASSERT_TRUE(s.hasValue());
  auto reference = importVispFolder(kVisp, path, handeye::Setup::EyeInHand, vispBoard());
  PipelineOptions o;
  PipelineReport r;
  NullProgress progress;
  ASSERT_TRUE(detectSession(*s, path, o, r, progress, StopToken()).isOk());
  ASSERT_TRUE(estimatePoses(*s, o, r).isOk());
  EXPECT_EQ(r.detected, 7u);
  EXPECT_EQ(r.rejected, 1u);
  EXPECT_EQ(s->samples[2].state, SampleState::Rejected);
  EXPECT_NE(s->samples[2].reason.find("decode"), std::string::npos);
  for (size_t i = 0; i < 8; ++i) {
    EXPECT_EQ(s->samples[i].id, reference->samples[i].id);
    expectNear(s->samples[i].baseFromGripper, reference->samples[i].baseFromGripper, 0);
  }
  const auto samples = poseSamples(*s);
  ASSERT_EQ(samples.size(), 7u);
  EXPECT_EQ(samples[2].id, "4");
  for (const auto& x : samples) EXPECT_LT(s->find(x.id)->pose->reprojectionRmsPx, 1.0);
}

// Only real intrinsics count as known (the guided checklist of the GUI and `acquire --suggest`
// ask this): none, a "nominal" guess or invalid values do not.
TEST(Session, IntrinsicsKnownOnlyForRealIntrinsics) {
  Session s;
  EXPECT_FALSE(intrinsicsKnown(s));
  camera::CameraIntrinsics k = camera::nominalIntrinsics();
  for (const char* source : {"file:camera.yaml", "calibrated", "given", "ground-truth"}) {
    s.camera = CameraInfo{k, source, 0.0};
    EXPECT_TRUE(intrinsicsKnown(s)) << source;
  }
  s.camera = CameraInfo{k, "nominal", 0.0};
  EXPECT_FALSE(intrinsicsKnown(s));
  k.fx = 0;
  s.camera = CameraInfo{k, "calibrated", 0.0};
  EXPECT_FALSE(intrinsicsKnown(s));
}

// New intrinsics: the poses estimated with wrong ones are estimated again, and the samples the
// pose step rejected for them are used again.
TEST(SessionPipeline, NewIntrinsicsEstimateThePosesAgain) {
  if (!fs::exists(kVisp)) GTEST_SKIP() << "dataset missing: " << kVisp;
  const std::string path = (tempDir("apply") / "s.json").string();
  auto s = importVispFolder(kVisp, path, handeye::Setup::EyeInHand, vispBoard());
  ASSERT_TRUE(s.hasValue());
  ASSERT_TRUE(s->camera.has_value());
  const CameraInfo real = *s->camera;
  CameraInfo wrong = real;
  wrong.intrinsics.fx *= 1.4;
  wrong.intrinsics.cx += 60;
  PipelineOptions o;
  PipelineReport r;
  NullProgress progress;
  s->camera = wrong;
  ASSERT_TRUE(detectSession(*s, path, o, r, progress, StopToken()).isOk());
  ASSERT_TRUE(estimatePoses(*s, o, r).isOk());
  ASSERT_GT(r.rejected, 0u) << "the wrong intrinsics reproject badly";
  ASSERT_TRUE(applyIntrinsics(*s, real, o, r).isOk());
  EXPECT_EQ(s->camera->source, real.source);
  EXPECT_EQ(r.detected, 8u);
  for (const auto& x : s->samples) {
    ASSERT_TRUE(x.pose.has_value()) << x.id;
    EXPECT_LT(x.pose->reprojectionRmsPx, 1.0) << x.id;
  }
  CameraInfo invalid = real;
  invalid.intrinsics.fy = -1;
  EXPECT_FALSE(applyIntrinsics(*s, invalid, o, r).isOk());
  EXPECT_EQ(s->camera->intrinsics.fy, real.intrinsics.fy);  // unchanged on an error
}
