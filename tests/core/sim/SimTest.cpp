// Synthetic sessions end to end: rendered images → detection → poses → hand-eye, against
// the generator's ground truth, for eye-in-hand and eye-to-hand; the renderer's corners
// against the true projections.
#include "camera/TargetPose.h"
#include "geometry/Rotation.h"
#include "handeye/HandEye.h"
#include "session/ReprojectionRefinement.h"
#include "session/SessionJson.h"
#include "session/SessionPipeline.h"
#include "sim/SyntheticSession.h"
#include "targets/TargetDetector.h"

#include <gtest/gtest.h>

#include <filesystem>

using namespace hew;
namespace fs = std::filesystem;

namespace {

struct Errors {
  double rotDeg = 0, transM = 0;
};

Errors compare(const geometry::Rigid3& a, const geometry::Rigid3& b) {
  return {geometry::angleBetween(a.rotation(), b.rotation()) * 180 / M_PI,
          (a.translation() - b.translation()).norm()};
}

// Detected corners against the truth projections, over all samples.
double cornerErrorRms(const sim::SyntheticSession& s, const session::Session& detected) {
  double sum = 0;
  size_t n = 0;
  for (size_t k = 0; k < detected.samples.size(); ++k) {
    const auto& x = detected.samples[k];
    if (!x.detection || !x.detection->found) continue;
    const auto a =
        *session::rigidFromJson16(s.groundTruth["samples"][k]["camera_from_target"], "a");
    std::vector<Eigen::Vector3d> pc;
    for (const auto& p : x.detection->objectPoints) pc.push_back(a * p);
    const auto px = s.session.camera->intrinsics.project(pc);
    for (size_t i = 0; i < px.size(); ++i) {
      sum += std::pow(px[i].x - x.detection->imagePoints[i].x(), 2) +
             std::pow(px[i].y - x.detection->imagePoints[i].y(), 2);
      ++n;
    }
  }
  return std::sqrt(sum / std::max<size_t>(n, 1) / 2.0);  // per axis
}

struct E2e {
  Errors handEye, world, refinedHandEye, refinedWorld;
  double cornerSigmaPx = 0;
  size_t used = 0;
};

E2e runE2e(handeye::Setup setup, const targets::TargetSpec* target, double noiseGrey,
           double blurPx = 1.5) {
  sim::SyntheticSessionOptions o = sim::defaultSyntheticOptions(setup);
  if (target) o.target = *target;
  o.samples = 15;
  o.seed = 42;
  o.render.blurSigmaPx = blurPx;
  o.render.noiseSigma = noiseGrey;
  o.robotNoiseM = 0.0001;  // 0.1 mm
  o.robotNoiseDeg = 0.01;
  NullProgress progress;
  auto gen = sim::generateSyntheticSession(o, progress, StopToken());
  EXPECT_TRUE(gen.hasValue()) << gen.status().toString();
  const fs::path dir =
      fs::temp_directory_path() / ("hew_sim_e2e_" + std::string(handeye::setupName(setup)));
  fs::remove_all(dir);
  EXPECT_TRUE(sim::writeSyntheticSession(*gen, dir.string()).isOk());
  const std::string path = (dir / "session.json").string();
  auto s = session::loadSession(path);
  EXPECT_TRUE(s.hasValue());
  session::PipelineOptions po;
  session::PipelineReport pr;
  EXPECT_TRUE(session::detectSession(*s, path, po, pr, progress, StopToken()).isOk());
  EXPECT_TRUE(session::estimatePoses(*s, po, pr).isOk());
  E2e r;
  r.cornerSigmaPx = cornerErrorRms(*gen, *s);
  const auto samples = session::poseSamples(*s);
  r.used = samples.size();
  handeye::HandEyeOptions ho;
  ho.setup = setup;
  auto rep = handeye::solveHandEye(samples, ho);
  EXPECT_TRUE(rep.hasValue()) << rep.status().toString();
  if (!rep || rep->selected < 0) return r;
  const auto& best = rep->results[static_cast<size_t>(rep->selected)];
  const bool inHand = setup == handeye::Setup::EyeInHand;
  const auto trueX = *session::rigidFromJson16(
      gen->groundTruth[inHand ? "gripper_from_camera" : "base_from_camera"], "x");
  const auto trueZ = *session::rigidFromJson16(
      gen->groundTruth[inHand ? "base_from_target" : "gripper_from_target"], "z");
  r.handEye = compare(best.handEye, trueX);
  r.world = compare(best.world, trueZ);
  auto ref = session::refineReprojection(*s, best.handEye, best.world, {});
  EXPECT_TRUE(ref.hasValue()) << ref.status().toString();
  session::RefinementOptions withIntrinsics;
  withIntrinsics.refineIntrinsics = true;
  auto refK = session::refineReprojection(*s, best.handEye, best.world, withIntrinsics);
  EXPECT_TRUE(refK.hasValue());
  if (refK) {
    EXPECT_TRUE(refK->refinedIntrinsics);
    EXPECT_LT(std::abs(refK->intrinsics.fx - o.camera.fx) / o.camera.fx, 0.01);
    // Freeing the intrinsics trades X's rotation against the principal point: measured
    // 0.26° (eye-in-hand) and 0.30° (eye-to-hand) against 0.03–0.07° with them fixed, which
    // is why --refine-intrinsics is off by default.
    const Errors k = compare(refK->handEye, trueX);
    std::printf("  with intrinsics refined: fx %.2f (truth %.2f), X err %.4f deg %.3f mm\n",
                refK->intrinsics.fx, o.camera.fx, k.rotDeg, k.transM * 1e3);
    EXPECT_LT(k.rotDeg, 0.5);
    EXPECT_LT(k.transM, 0.002);
    EXPECT_LE(refK->rmsAfterPx, ref ? ref->rmsAfterPx + 1e-9 : 1e9);
  }
  if (ref) {
    r.refinedHandEye = compare(ref->handEye, trueX);
    r.refinedWorld = compare(ref->world, trueZ);
    EXPECT_LE(ref->rmsAfterPx, ref->rmsBeforePx);
  }
  std::printf(
      "%s %s: corner sigma %.3f px, %zu samples; X err %.4f deg %.3f mm, Z err %.4f deg %.3f mm; "
      "refined X %.4f deg %.3f mm, Z %.4f deg %.3f mm\n",
      handeye::setupName(setup), targets::targetTypeName(o.target.type), r.cornerSigmaPx, r.used,
      r.handEye.rotDeg, r.handEye.transM * 1e3, r.world.rotDeg, r.world.transM * 1e3,
      r.refinedHandEye.rotDeg, r.refinedHandEye.transM * 1e3, r.refinedWorld.rotDeg,
      r.refinedWorld.transM * 1e3);
  return r;
}

}  // namespace

TEST(SyntheticRenderer, CornersLandOnTheTrueProjections) {
  sim::SyntheticSessionOptions o = sim::defaultSyntheticOptions(handeye::Setup::EyeInHand);
  o.samples = 4;
  o.render.blurSigmaPx = 0.7;
  o.render.noiseSigma = 0.0;
  NullProgress progress;
  auto gen = sim::generateSyntheticSession(o, progress, StopToken());
  ASSERT_TRUE(gen.hasValue()) << gen.status().toString();
  auto det = targets::TargetDetector::create(o.target);
  session::Session s = gen->session;
  for (size_t k = 0; k < gen->images.size(); ++k) {
    s.samples[k].detection = (*det)->detect(gen->images[k]);
    ASSERT_TRUE(s.samples[k].detection->found) << k;
  }
  EXPECT_LT(cornerErrorRms(*gen, s), 0.06);
}

// Issue 4: 15 samples, image noise σ ≈ 0.3 px after blur, robot repeatability 0.1 mm /
// 0.01° → X (and Z) within 0.1° and 1 mm of the truth.
TEST(SyntheticEndToEnd, EyeInHandChessboard) {
  const E2e r = runE2e(handeye::Setup::EyeInHand, nullptr, 28.0);
  EXPECT_EQ(r.used, 15u);
  // Blur σ = 1.5 px and grey noise σ = 28 give detected corners σ ≈ 0.3 px per axis.
  EXPECT_GT(r.cornerSigmaPx, 0.25);
  EXPECT_LT(r.cornerSigmaPx, 0.4);
  EXPECT_LT(r.handEye.rotDeg, 0.1);
  EXPECT_LT(r.handEye.transM, 0.001);
  EXPECT_LT(r.world.rotDeg, 0.1);
  EXPECT_LT(r.world.transM, 0.001);
  EXPECT_LT(r.refinedHandEye.rotDeg, 0.1);
  EXPECT_LT(r.refinedHandEye.transM, 0.001);
  EXPECT_LT(r.refinedWorld.rotDeg, 0.1);
  EXPECT_LT(r.refinedWorld.transM, 0.001);
}

TEST(SyntheticEndToEnd, EyeToHandChessboard) {
  const E2e r = runE2e(handeye::Setup::EyeToHand, nullptr, 28.0);
  EXPECT_EQ(r.used, 15u);
  EXPECT_GT(r.cornerSigmaPx, 0.25);
  EXPECT_LT(r.cornerSigmaPx, 0.4);
  EXPECT_LT(r.handEye.rotDeg, 0.1);
  EXPECT_LT(r.handEye.transM, 0.001);
  EXPECT_LT(r.world.rotDeg, 0.1);
  EXPECT_LT(r.world.transM, 0.001);
  EXPECT_LT(r.refinedHandEye.rotDeg, 0.1);
  EXPECT_LT(r.refinedHandEye.transM, 0.001);
}

// AprilGrid corners degrade faster with blur (small X-junctions): milder images.
TEST(SyntheticEndToEnd, EyeToHandAprilGridMildImages) {
  targets::TargetSpec grid;
  grid.type = targets::TargetType::AprilGrid;
  grid.cols = 6;
  grid.rows = 4;
  grid.markerSize = 0.025;
  grid.spacing = 0.3;
  grid.dictionary = "tag36h11";
  const E2e r = runE2e(handeye::Setup::EyeToHand, &grid, 12.0, 1.0);
  EXPECT_EQ(r.used, 15u);
  EXPECT_LT(r.handEye.rotDeg, 0.1);
  EXPECT_LT(r.handEye.transM, 0.001);
  EXPECT_LT(r.world.rotDeg, 0.1);
  EXPECT_LT(r.world.transM, 0.001);
}
