// The next-pose advisor (core): suggestions keep the board in view and widen the axis
// coverage; the singular values are well defined with fewer than 3 axes.
#include "acquisition/NextPoseAdvisor.h"
#include "acquisition/SimulatedCell.h"
#include "geometry/Rotation.h"
#include "session/SessionJson.h"

#include <gtest/gtest.h>

using namespace hew;
using namespace hew::acquisition;

namespace {

handeye::PoseSample sampleAt(SimulatedCell& cell, const std::string& id) {
  const auto truth = cell.truthSample(id);
  auto p = cell.robot().currentPose();
  return {id, p->baseFromGripper, *session::rigidFromJson16(truth["camera_from_target"], "a")};
}

// The points and the outline a detector needs (what the cell checks before it moves).
std::vector<Eigen::Vector3d> boardOutline(const SimulatedCell& cell) {
  std::vector<Eigen::Vector3d> pts = cell.layout().points;
  for (const auto& c : detectableCorners(cell.layout())) pts.emplace_back(c.x(), c.y(), 0.0);
  return pts;
}

}  // namespace

TEST(NextPoseAdvisor, FirstSampleAdvice) {
  AdvisorInput in;
  in.camera = defaultSimulatedCell(handeye::Setup::EyeInHand).camera;
  const auto r = adviseNextPose(in);
  EXPECT_FALSE(r.next.found);
  EXPECT_NE(r.next.message.find("first sample"), std::string::npos);
}

TEST(NextPoseAdvisor, SuggestionsAreReachableAndWidenTheAxes) {
  SimulatedCellOptions o = defaultSimulatedCell(handeye::Setup::EyeInHand);
  o.robotNoiseDeg = 0;
  o.robotNoiseM = 0;
  auto cell = SimulatedCell::create(o);
  ASSERT_TRUE(cell.hasValue());
  AdvisorInput in;
  in.camera = o.camera;
  in.boardPoints = boardOutline(**cell);
  in.gripperFromCamera = o.handEye;  // the truth, as an exact estimate would be
  in.samples.push_back(sampleAt(**cell, "1"));
  double previousSigma = -1;
  for (int k = 2; k <= 6; ++k) {
    const CoverageReport r = adviseNextPose(in);
    ASSERT_TRUE(r.next.found) << r.next.message;
    ASSERT_TRUE(r.next.baseFromGripper.has_value());
    EXPECT_TRUE(r.singularValues.allFinite());
    if (in.samples.size() < 4) EXPECT_EQ(r.singularValues[2], 0.0);  // fewer than 3 axes
    EXPECT_LE(r.next.tiltDeg, in.limits.maxTiltDeg);
    // The coverage the message reports, σ_min of the stacked unit axes (not divided by √n),
    // never drops with a new motion (a row added to a matrix lowers none of its singular
    // values); divided by √n, as singularValues is, it may.
    const double n = static_cast<double>(r.axes.size());
    const double now = r.singularValues.minCoeff() * std::sqrt(n);
    const double after = r.next.predictedSigmaMin * std::sqrt(n + 1);
    EXPECT_GE(after, now - 1e-12);
    EXPECT_GE(now, previousSigma - 1e-12);  // and what was predicted is what the view gave
    previousSigma = after;
    const Status st = (*cell)->moveTo(*r.next.baseFromGripper);
    ASSERT_TRUE(st.isOk()) << st.message();  // the board stays in view from the suggested pose
    in.samples.push_back(sampleAt(**cell, std::to_string(k)));
  }
  const CoverageReport last = adviseNextPose(in);
  EXPECT_GT(last.singularValues.minCoeff(), 0.2);  // 5 motions about well spread axes
  EXPECT_EQ(last.axes.size(), 5u);
}

TEST(NextPoseAdvisor, ViewSeparationAndOrbitFromAnySample) {
  SimulatedCellOptions o = defaultSimulatedCell(handeye::Setup::EyeInHand);
  auto cell = SimulatedCell::create(o);
  ASSERT_TRUE(cell.hasValue());
  AdvisorInput in;
  in.camera = o.camera;
  in.boardPoints = boardOutline(**cell);
  in.gripperFromCamera = o.handEye;
  in.samples.push_back(sampleAt(**cell, "a"));
  in.limits.minViewSeparationDeg = 10;
  in.limits.orbitFromAnySample = true;
  for (int k = 0; k < 3; ++k) {
    const CoverageReport r = adviseNextPose(in);
    ASSERT_TRUE(r.next.found) << r.next.message;
    ASSERT_TRUE((*cell)->moveTo(*r.next.baseFromGripper).isOk());
    const auto s = sampleAt(**cell, "b" + std::to_string(k));
    for (const auto& x : in.samples)
      EXPECT_GE(
          geometry::angleBetween(x.cameraFromTarget.rotation(), s.cameraFromTarget.rotation()) *
              180 / M_PI,
          9.9);
    in.samples.push_back(s);
  }
}
