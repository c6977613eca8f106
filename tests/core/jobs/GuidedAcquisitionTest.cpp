// The guided-acquisition policy (core/jobs): its proposals keep the hard limits, it backs
// off down its ladder after an unreachable pose or a preview without the target, its
// retakes are the assessment's, and the same input gives the same answer.
#include "../handeye/SyntheticScene.h"
#include "acquisition/SimulatedCell.h"
#include "jobs/Calibration.h"
#include "jobs/GuidedAcquisition.h"
#include "session/SessionJson.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace hew::jobs {
namespace {

using acquisition::SimulatedCell;

std::unique_ptr<SimulatedCell> quietCell() {
  acquisition::SimulatedCellOptions o =
      acquisition::defaultSimulatedCell(handeye::Setup::EyeInHand);
  o.robotNoiseDeg = 0;
  o.robotNoiseM = 0;
  auto cell = SimulatedCell::create(o);
  EXPECT_TRUE(cell.hasValue()) << cell.status().toString();
  return std::move(*cell);
}

// A session as the recorder and the pipeline leave it: the cell's target and camera, and
// one detected sample with its camera_from_target where the arm is now.
session::Session emptySession(const SimulatedCell& cell) {
  session::Session s;
  s.setup = handeye::Setup::EyeInHand;
  s.target = cell.options().target;
  s.camera = session::CameraInfo{cell.intrinsics(), "ground-truth", 0.0};
  return s;
}

void addSample(session::Session& s, SimulatedCell& cell) {
  session::Sample x;
  x.id = std::to_string(s.samples.size() + 1);
  auto pose = cell.robot().currentPose();
  ASSERT_TRUE(pose.hasValue());
  x.baseFromGripper = pose->baseFromGripper;
  x.state = session::SampleState::Detected;
  auto a = session::rigidFromJson16(cell.truthSample(x.id)["camera_from_target"], "a");
  ASSERT_TRUE(a.hasValue());
  x.pose = session::SamplePose{*a, "given"};
  s.samples.push_back(std::move(x));
}

// The arm at the cell's home pose and a session with the view from there.
session::Session homeSession(SimulatedCell& cell) {
  EXPECT_TRUE(cell.moveTo(cell.homePose()).isOk());
  session::Session s = emptySession(cell);
  addSample(s, cell);
  return s;
}

// The limits a rung of the ladder must keep (those of the options, the move shortened).
double rungMaxMoveDeg(const GuidedAcquisitionOptions& o, const Proposal& p) {
  if (p.rung == 0)
    return p.mount == MountSource::Nominal ? std::min(o.limits.maxMoveDeg, o.nominalMaxMoveDeg)
                                           : o.limits.maxMoveDeg;
  return std::min(o.limits.maxMoveDeg, o.backOff[p.rung - 1].maxMoveDeg);
}

void expectWithinLimits(const GuidedAcquisitionOptions& o, const Proposal& p) {
  ASSERT_TRUE(p.found()) << p.next().message;
  const auto& n = p.next();
  EXPECT_LE(std::abs(n.angleDeg), rungMaxMoveDeg(o, p) + 1e-9);
  EXPECT_LE(n.tiltDeg, o.limits.maxTiltDeg + 1e-9);
  if (p.rung == 0 || o.backOff[p.rung - 1].keepMinTilt)
    EXPECT_GE(n.tiltDeg, o.limits.minTiltDeg - 1e-9);
  ASSERT_TRUE(n.baseFromGripper.has_value());
  const Eigen::Vector3d t = n.baseFromGripper->translation();
  const double radius = std::hypot(t.x(), t.y());
  EXPECT_GE(radius, o.limits.minRadiusM - 1e-12);
  EXPECT_LE(radius, o.limits.maxRadiusM + 1e-12);
  EXPECT_GE(t.z(), o.limits.minHeightM - 1e-12);
  EXPECT_LE(t.z(), o.limits.maxHeightM + 1e-12);
}

// The quiet cell as a commanded robot whose previews always see the target (its moveTo
// already refuses poses from which the camera would lose the print).
class CellMover final : public CommandedCell {
 public:
  explicit CellMover(SimulatedCell& cell) : cell_(cell) {}
  Status moveTo(const geometry::Rigid3& baseFromGripper) override {
    return cell_.moveTo(baseFromGripper);
  }
  Status previewShowsTarget() override { return Status::ok(); }

 private:
  SimulatedCell& cell_;
};

// A robot that refuses the first `refuse` moves and whose first `blind` previews miss.
class FakeCell final : public CommandedCell {
 public:
  int refuse = 0, blind = 0;
  std::vector<geometry::Rigid3> moves;
  Status moveTo(const geometry::Rigid3& baseFromGripper) override {
    moves.push_back(baseFromGripper);
    if (refuse > 0) {
      --refuse;
      return Status::invalidInput("out of reach");
    }
    return Status::ok();
  }
  Status previewShowsTarget() override {
    if (blind > 0) {
      --blind;
      return Status::invalidInput("target not seen");
    }
    return Status::ok();
  }
};

TEST(GuidedAcquisition, ProposalsKeepTheLimitsAndTheMountFollowsTheViews) {
  auto cell = quietCell();
  ASSERT_TRUE(cell->moveTo(cell->homePose()).isOk());
  GuidedAcquisitionOptions o;
  o.limits.maxTiltDeg = 35;
  o.limits.minTiltDeg = 10;
  o.limits.maxMoveDeg = 30;
  o.limits.maxRadiusM = 0.8;
  ASSERT_TRUE(o.check(nullptr));
  const GuidedAcquisition policy(o);
  session::Session s = emptySession(*cell);
  // No view yet: the first sample, wherever the board is in view.
  const Proposal first = policy.propose(guidedInput(s));
  EXPECT_FALSE(first.found());
  EXPECT_NE(first.next().message.find("first sample"), std::string::npos);
  addSample(s, *cell);
  for (int k = 0; k < 6; ++k) {
    const GuidedInput in = guidedInput(s);
    const Proposal p = policy.propose(in);
    EXPECT_EQ(p.mount, in.views.size() >= 3 ? MountSource::Estimated : MountSource::Nominal);
    expectWithinLimits(o, p);
    auto from = cell->robot().currentPose();
    ASSERT_TRUE(from.hasValue());
    CellMover mover(*cell);
    auto v = policy.visit(in, p, mover, from->baseFromGripper, StopToken());
    ASSERT_TRUE(v.hasValue()) << v.status().toString();
    expectWithinLimits(o, v->reached);  // a back-off keeps the hard limits too
    addSample(s, *cell);
  }
  // Solved over exactly these views: the result's X is the mount.
  NullProgress progress;
  auto result = solveSession(s, s.settings, progress, StopToken());
  ASSERT_TRUE(result.hasValue());
  s.result = *result;
  const GuidedInput solved = guidedInput(s);
  ASSERT_TRUE(solved.solvedGripperFromCamera.has_value());
  const Proposal p = policy.propose(solved);
  EXPECT_EQ(p.mount, MountSource::Solved);
  expectWithinLimits(o, p);
  // One more view than the result was solved over: an estimate again.
  addSample(s, *cell);
  EXPECT_FALSE(guidedInput(s).solvedGripperFromCamera.has_value());
}

TEST(GuidedAcquisition, BacksOffAfterAnUnreachablePoseOrATargetNotSeen) {
  auto cell = quietCell();
  session::Session s = homeSession(*cell);
  const GuidedAcquisitionOptions o;
  const GuidedAcquisition policy(o);
  const GuidedInput in = guidedInput(s);
  const geometry::Rigid3 from = s.samples.back().baseFromGripper;
  const Proposal first = policy.propose(in);
  ASSERT_TRUE(first.found()) << first.next().message;
  EXPECT_EQ(first.rung, 0u);

  // Unreachable twice: two rungs further down, each keeping its shorter move.
  FakeCell refusing;
  refusing.refuse = 2;
  auto v = policy.visit(in, first, refusing, from, StopToken());
  ASSERT_TRUE(v.hasValue()) << v.status().toString();
  EXPECT_EQ(v->refusals, (std::vector<std::string>{"out of reach", "out of reach"}));
  EXPECT_GE(v->reached.rung, 2u);
  expectWithinLimits(o, v->reached);
  EXPECT_EQ(refusing.moves.size(), 3u);
  EXPECT_EQ(refusing.moves.back().matrix(), v->reached.next().baseFromGripper->matrix());
  // The back-off is the policy's own: the same as asking for the next rungs.
  Proposal manual = first;
  for (int i = 0; i < 2; ++i) manual = policy.backOff(in, manual);
  EXPECT_EQ(manual.rung, v->reached.rung);
  EXPECT_EQ(manual.next().baseFromGripper->matrix(), v->reached.next().baseFromGripper->matrix());

  // The target not seen from there: back to where it was, then a smaller move.
  FakeCell blind;
  blind.blind = 1;
  auto w = policy.visit(in, first, blind, from, StopToken());
  ASSERT_TRUE(w.hasValue()) << w.status().toString();
  EXPECT_EQ(w->refusals, std::vector<std::string>{"target not seen"});
  ASSERT_EQ(blind.moves.size(), 3u);
  EXPECT_EQ(blind.moves[1].matrix(), from.matrix());
  EXPECT_GT(w->reached.rung, first.rung);
  EXPECT_LE(std::abs(w->reached.next().angleDeg), o.backOff[w->reached.rung - 1].maxMoveDeg + 1e-9);

  // Nothing reachable: every rung is tried once, then a degenerate-data error with the reason.
  FakeCell wall;
  wall.refuse = 1000;
  auto none = policy.visit(in, first, wall, from, StopToken());
  ASSERT_FALSE(none.hasValue());
  EXPECT_EQ(none.status().code(), StatusCode::Degenerate);
  EXPECT_NE(none.status().message().find("out of reach"), std::string::npos);
  EXPECT_LE(wall.moves.size(), policy.rungs());
  // A stop between rungs.
  StopSource stop;
  stop.requestStop();
  FakeCell idle;
  EXPECT_EQ(policy.visit(in, first, idle, from, stop.token()).status().code(),
            StatusCode::Cancelled);
  EXPECT_TRUE(idle.moves.empty());
  // A sample whose frame misses the target is taken again a bounded number of times.
  EXPECT_TRUE(policy.retakeFrame(o.maxFrameRetakes - 1));
  EXPECT_FALSE(policy.retakeFrame(o.maxFrameRetakes));
}

TEST(GuidedAcquisition, RetakesAreTheAssessments) {
  std::mt19937 rng(11);
  const auto scene = synth::makeScene(rng, 12, synth::randomRigid(rng, 1.0, 0.1), 1.2);
  session::Session s;
  for (size_t i = 0; i < scene.samples.size(); ++i) {
    const auto& p = scene.samples[i];
    session::Sample x;
    x.id = p.id;
    x.baseFromGripper = p.baseFromGripper;
    if (i == 3 || i == 8)  // a robot pose off by 3 cm and 2°: these samples break the chain
      x.baseFromGripper = x.baseFromGripper * geometry::Rigid3(geometry::rotationFromAxisAngle(
                                                                   Eigen::Vector3d::UnitX(), 0.035),
                                                               Eigen::Vector3d(0.03, 0, 0));
    x.state = session::SampleState::Detected;
    x.pose = session::SamplePose{p.cameraFromTarget, "given"};
    s.samples.push_back(x);
  }
  EXPECT_TRUE(guidedInput(s).retakes.empty());  // unsolved: nothing to take again
  NullProgress progress;
  auto result = solveSession(s, s.settings, progress, StopToken());
  ASSERT_TRUE(result.hasValue());
  s.result = *result;
  const session::Verdict& verdict = s.result->assessment.verdict;
  ASSERT_FALSE(verdict.retakes.empty());
  const GuidedInput in = guidedInput(s);
  const Proposal p = GuidedAcquisition().propose(in);
  for (const auto* list : {&in.retakes, &p.retakes}) {
    ASSERT_EQ(list->size(), verdict.retakes.size());
    for (size_t i = 0; i < list->size(); ++i) {
      const Retake& r = (*list)[i];
      EXPECT_EQ(r.id, verdict.retakes[i]);
      EXPECT_EQ(s.samples[r.index].id, r.id);
      EXPECT_EQ(r.reason, s.result->assessment.samples[r.index].reason);
      EXPECT_FALSE(r.reason.empty());
    }
  }
}

TEST(GuidedAcquisition, TheSameSessionGivesTheSameProposal) {
  auto cell = quietCell();
  session::Session s = homeSession(*cell);
  const GuidedAcquisition policy;
  CellMover mover(*cell);
  for (int k = 0; k < 3; ++k) {
    const GuidedInput in = guidedInput(s);
    const auto v =
        policy.visit(in, policy.propose(in), mover, s.samples.back().baseFromGripper, StopToken());
    ASSERT_TRUE(v.hasValue()) << v.status().toString();
    addSample(s, *cell);
  }
  // Twice on one input, and on the session written and read back: bit for bit.
  const Proposal a = policy.propose(guidedInput(s));
  const Proposal b = policy.propose(guidedInput(s));
  auto reread = session::sessionFromJson(session::sessionToJson(s));
  ASSERT_TRUE(reread.hasValue()) << reread.status().toString();
  const Proposal c = GuidedAcquisition(GuidedAcquisitionOptions{}).propose(guidedInput(*reread));
  ASSERT_TRUE(a.found());
  EXPECT_EQ(a.mount, MountSource::Estimated);
  for (const Proposal* q : {&b, &c}) {
    EXPECT_EQ(q->rung, a.rung);
    EXPECT_EQ(q->next().message, a.next().message);
    EXPECT_EQ(q->next().baseFromGripper->matrix(), a.next().baseFromGripper->matrix());
    EXPECT_EQ(proposalToJson(*q), proposalToJson(a));
  }
}

// The suggestion says when it assumed the nominal camera (no intrinsics, or a "nominal" one),
// as the GUI's checklist does: the same core function decides.
TEST(GuidedAcquisition, SaysWhenTheIntrinsicsAreOnlyNominal) {
  auto cell = quietCell();
  session::Session s = emptySession(*cell);
  EXPECT_TRUE(guidedInput(s).cameraKnown);
  const GuidedAcquisition policy;
  EXPECT_TRUE(proposalToJson(policy.propose(guidedInput(s)))["intrinsics_known"].get<bool>());
  s.camera->source = "nominal";
  EXPECT_FALSE(guidedInput(s).cameraKnown);
  s.camera.reset();
  const GuidedInput in = guidedInput(s);
  EXPECT_FALSE(in.cameraKnown);
  ASSERT_TRUE(in.camera.has_value());
  EXPECT_EQ(in.camera->fx, camera::nominalIntrinsics().fx);
  EXPECT_FALSE(proposalToJson(policy.propose(in))["intrinsics_known"].get<bool>());
  // The live panel's simulated cell gives its true camera: known.
  EXPECT_TRUE(guidedInput(s, cell->intrinsics()).cameraKnown);
}

TEST(GuidedAcquisition, OptionsAreChecked) {
  std::string why;
  EXPECT_TRUE(GuidedAcquisitionOptions{}.check(&why)) << why;
  GuidedAcquisitionOptions o;
  o.limits.minTiltDeg = 50;  // above the largest tilt (45)
  EXPECT_FALSE(o.check(&why));
  EXPECT_NE(why.find("smallest board tilt"), std::string::npos);
  o = {};
  o.backOff.push_back({-1.0, true});
  EXPECT_FALSE(GuidedAcquisition(o).check(&why));
  EXPECT_NE(why.find("back-off"), std::string::npos);
}

}  // namespace
}  // namespace hew::jobs
