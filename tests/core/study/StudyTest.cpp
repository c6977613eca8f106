// The chapter 2 study controllers (core/study): their protocols are right on exact data,
// a subset of cases gives the numbers of the whole study, a stop is honoured, bad options
// are refused, and the peer adapter reads OpenCV's frames as ours.
#include "RigidMatchers.h"
#include "geometry/Rotation.h"
#include "study/HandEyeStudy.h"
#include "study/OpenCvPeer.h"
#include "study/ProjectionStudy.h"
#include "study/ResidualTables.h"
#include "study/RobotWorldStudy.h"
#include "study/StudyNoise.h"
#include "study/detail/HandEyeTrials.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace hew::study {
namespace {

using geometry::Rigid3;

class StopAfter final : public ProgressSink {
 public:
  StopAfter(StopSource& source, int reports) : source_(source), left_(reports) {}
  void report(double, const std::string&) override {
    if (--left_ <= 0) source_.requestStop();
  }

 private:
  StopSource& source_;
  int left_;
};

// With no noise every estimator of every protocol recovers X: the frames of the protocol
// (A X = X B with B = X⁻¹ A_{i+1} A_i⁻¹ X) and of the absolute samples are consistent.
TEST(HandEyeStudy, EveryProtocolIsExactWithoutNoise) {
  for (HandEyeProtocol p :
       {HandEyeProtocol::Positions, HandEyeProtocol::Motions, HandEyeProtocol::Absolute}) {
    for (int n : {2, 4}) {
      HandEyeCase c;
      c.protocol = p;
      c.figure = p == HandEyeProtocol::Absolute ? "absolute" : "2.12";
      c.n = p == HandEyeProtocol::Absolute ? n + 4 : n;
      std::mt19937 rng = caseGenerator(7, static_cast<std::uint32_t>(n));
      std::vector<detail::MethodAccumulator> acc;
      ASSERT_TRUE(detail::runHandEyeCase(c, 20, rng, StopToken(), &acc));
      ASSERT_EQ(acc.size(), p == HandEyeProtocol::Absolute ? 8u : 4u);
      for (const auto& a : acc) {
        SCOPED_TRACE(std::string(handEyeProtocolName(p)) + " n=" + std::to_string(n) + " " +
                     a.method);
        // OpenCV 4.6's Tsai, Horaud and Daniilidis break on motions near 180° (README): the
        // absolute protocol's Haar orientations reach them; only Park and Andreff are held.
        if (a.method == "opencv-tsai" || a.method == "opencv-horaud" ||
            a.method == "opencv-daniilidis")
          continue;
        EXPECT_EQ(a.failures, 0);
        ASSERT_EQ(a.count, 20);
        EXPECT_LT(std::sqrt(a.sumRot2 / a.count), 1e-6);
        EXPECT_LT(std::sqrt(a.sumTr2 / a.count), 1e-6);
      }
    }
  }
}

// The thesis' n = 2 rule: the two motions' axes at least 30° apart, at every trial.
TEST(HandEyeStudy, PositionsProtocolKeepsTwoAxesApart) {
  HandEyeCase c;
  c.protocol = HandEyeProtocol::Positions;
  c.figure = "2.8";
  c.levelPct = 6.0;
  c.n = 2;
  std::mt19937 rng = caseGenerator(3, 1);
  std::vector<detail::MethodAccumulator> acc;
  ASSERT_TRUE(detail::runHandEyeCase(c, 300, rng, StopToken(), &acc));
  // Without the rule, nearly parallel axes blow the RMS translation error past 100 %.
  const auto& nonlinear = acc[2];
  ASSERT_EQ(nonlinear.method, "nonlinear");
  EXPECT_LT(std::sqrt(nonlinear.sumTr2 / nonlinear.count) / 0.157, 0.5);
}

TEST(HandEyeStudy, ASubsetGivesTheNumbersOfTheWholeStudyOnAnyThreadCount) {
  HandEyeStudyOptions whole;
  whole.trials = 4;
  whole.protocols = {HandEyeProtocol::Positions, HandEyeProtocol::Motions};
  whole.threads = 2;
  HandEyeStudyOptions part = whole;
  part.figures = {"2.12"};
  part.protocols = {HandEyeProtocol::Motions};
  part.threads = 1;
  NullProgress progress;
  const auto all = runHandEyeStudy(whole, progress, StopToken());
  const auto some = runHandEyeStudy(part, progress, StopToken());
  ASSERT_TRUE(all) << all.status().message();
  ASSERT_TRUE(some) << some.status().message();
  ASSERT_EQ(some->size(), 8u * 4u);  // n = 2..9, four estimators
  for (const auto& r : *some) {
    const auto match = std::find_if(all->begin(), all->end(), [&](const HandEyeStudyRow& a) {
      return a.c.protocol == r.c.protocol && a.c.figure == r.c.figure && a.c.n == r.c.n &&
             a.method == r.method;
    });
    ASSERT_NE(match, all->end());
    EXPECT_EQ(match->eRot, r.eRot) << r.method << " n=" << r.c.n;
    EXPECT_EQ(match->eTrRel, r.eTrRel) << r.method << " n=" << r.c.n;
  }
}

TEST(HandEyeStudy, RefusesBadOptionsAndHonoursAStop) {
  HandEyeStudyOptions o;
  std::string why;
  o.trials = 0;
  EXPECT_FALSE(o.check(&why));
  EXPECT_NE(why.find("trials"), std::string::npos);
  o.trials = 10;
  o.figures = {"2.7"};
  EXPECT_FALSE(o.check(&why));
  EXPECT_NE(why.find("2.7"), std::string::npos);
  NullProgress quiet;
  const auto refused = runHandEyeStudy(o, quiet, StopToken());
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.status().code(), StatusCode::InvalidInput);

  HandEyeStudyOptions big;  // 127 cases: minutes unless the stop is honoured
  big.trials = 300;
  StopSource source;
  StopAfter progress(source, 2);
  const auto stopped = runHandEyeStudy(big, progress, source.token());
  ASSERT_FALSE(stopped);
  EXPECT_EQ(stopped.status().code(), StatusCode::Cancelled);
}

TEST(HandEyeStudy, CsvAndSummaryArePureFunctionsOfTheRows) {
  HandEyeStudyOptions o;
  o.trials = 3;
  o.figures = {"2.9", "2.12", "absolute"};
  NullProgress progress;
  const auto rows = runHandEyeStudy(o, progress, StopToken());
  ASSERT_TRUE(rows) << rows.status().message();
  const std::string csv = handEyeStudyCsv(*rows);
  EXPECT_EQ(csv, handEyeStudyCsv(*rows));
  std::istringstream in(csv);
  std::string header, line;
  std::getline(in, header);
  const auto columns = std::count(header.begin(), header.end(), ',');
  size_t lines = 0;
  while (std::getline(in, line)) {
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), columns) << line;
    ++lines;
  }
  EXPECT_EQ(lines, rows->size());
  const std::string md = handEyeStudyMarkdown(*rows);
  EXPECT_EQ(md, handEyeStudyMarkdown(*rows));
  EXPECT_NE(md.find("Fig. 2.12, n = 4"), std::string::npos) << md;
  const auto claims = handEyeThesisClaims(*rows, HandEyeProtocol::Positions);
  // Fig. 2.9 alone: the two stability claims (not the precise-translation one, which needs
  // fig. 2.8), 2.9b (2) and 2.12 (2).
  ASSERT_EQ(claims.size(), 6u);
  EXPECT_EQ(claims[0].id, "2.8-2.11/nonlinear-most-stable");
  EXPECT_NE(md.find("| π |"), std::string::npos) << md;
}

TEST(RobotWorldStudy, ExactWithoutNoiseAndStoppable) {
  RobotWorldStudyOptions o;
  o.trials = 5;
  o.figures = {"2.18"};
  NullProgress progress;
  const auto rows = runRobotWorldStudy(o, progress, StopToken());
  ASSERT_TRUE(rows) << rows.status().message();
  EXPECT_EQ(rows->size(), 6u * 4u);
  EXPECT_NE(robotWorldStudyMarkdown(*rows).find("Fig. 2.18"), std::string::npos);
  std::string why;
  o.figures = {"2.8"};
  EXPECT_FALSE(o.check(&why));
  RobotWorldStudyOptions big;
  StopSource source;
  StopAfter stopper(source, 1);
  const auto stopped = runRobotWorldStudy(big, stopper, source.token());
  ASSERT_FALSE(stopped);
  EXPECT_EQ(stopped.status().code(), StatusCode::Cancelled);
}

// The peer adapter: OpenCV's answers in our frames on exact eye-in-hand data with motions
// of 10–50° (where OpenCV 4.6's methods are all sound).
TEST(OpenCvPeer, ReadsOpenCvsFramesAsOurs) {
  std::mt19937 rng(11);
  const Rigid3 gripperFromCamera(geometry::rotationFromAxisAngle(randomDirection(rng), 0.4),
                                 Eigen::Vector3d(0.05, -0.02, 0.1));
  const Rigid3 baseFromTarget(geometry::rotationFromAxisAngle(randomDirection(rng), 2.0),
                              Eigen::Vector3d(0.6, 0.1, 0.2));
  std::vector<handeye::PoseSample> samples;
  std::uniform_real_distribution<double> angle(10.0 / kDegPerRad, 50.0 / kDegPerRad);
  for (int i = 0; i < 8; ++i) {
    const Rigid3 baseFromGripper(geometry::rotationFromAxisAngle(randomDirection(rng), angle(rng)),
                                 Eigen::Vector3d(0.3, 0.0, 0.4) + 0.1 * randomDirection(rng));
    samples.push_back({std::to_string(i), baseFromGripper,
                       (baseFromGripper * gripperFromCamera).inverse() * baseFromTarget});
  }
  for (const auto& m : peer::openCvHandEyeMethods()) {
    const auto x = peer::solveHandEye(samples, m.method);
    ASSERT_TRUE(x) << m.name;
    EXPECT_RIGID_NEAR(*x, gripperFromCamera, 1e-6, 1e-6) << m.name;
  }
  const Rigid3 targetFromBase = baseFromTarget.inverse();
  const Rigid3 cameraFromGripper = gripperFromCamera.inverse();
  for (const auto& m : peer::openCvRobotWorldMethods()) {
    const auto answer = peer::solveRobotWorld(samples, m.method);
    ASSERT_TRUE(answer) << m.name;
    EXPECT_RIGID_NEAR(answer->cameraFromGripper, cameraFromGripper, 1e-6, 1e-6) << m.name;
    EXPECT_RIGID_NEAR(answer->targetFromBase, targetFromBase, 1e-6, 1e-6) << m.name;
  }
  std::vector<handeye::PoseSample> tooFew(samples.begin(), samples.begin() + 1);
  EXPECT_FALSE(peer::solveHandEye(tooFew, cv::CALIB_HAND_EYE_PARK));
}

}  // namespace
}  // namespace hew::study

namespace hew::study {
namespace {

// Noise-free, both formulations give the true lines of sight (the rig, the decomposition of
// M for AX = XB and eq. 2.14–2.15 for MY = M'YB agree); with noise MY = M'YB, which does not
// split M, is the more accurate (the thesis' Tab. 2.2–2.3 claim, measured 0.13° against
// 0.18° at 0.2 px, 100 configurations).
TEST(ProjectionStudy, ExactWithoutNoiseAndProjectiveFormulationAheadWithNoise) {
  ProjectionStudyOptions o;
  o.trials = 30;
  o.cases = {{7, 0.0, 0.0, 0.0}, {7, 0.2, 0.0, 0.0}};
  NullProgress progress;
  const auto rows = runProjectionStudy(o, progress, StopToken());
  ASSERT_TRUE(rows) << rows.status().message();
  ASSERT_EQ(rows->size(), 12u);
  for (size_t i = 0; i < 6; ++i) {
    EXPECT_EQ((*rows)[i].failures, 0);
    EXPECT_LT((*rows)[i].lineAngleDeg, 1e-6) << (*rows)[i].formulation << " " << (*rows)[i].method;
    EXPECT_LT((*rows)[i].lineDistanceMm, 1e-5);
  }
  for (size_t m = 0; m < 3; ++m) {
    const auto& classical = (*rows)[6 + m];
    const auto& projective = (*rows)[9 + m];
    EXPECT_LT(projective.lineAngleDeg, classical.lineAngleDeg) << classical.method;
    EXPECT_LT(projective.lineDistanceMm, classical.lineDistanceMm) << classical.method;
    EXPECT_GT(projective.lineAngleDeg, 0.01);  // the noise is there
  }
  o.cases = {{2, 0.1, 0.0, 0.0}};
  std::string why;
  EXPECT_FALSE(o.check(&why));
}

}  // namespace
}  // namespace hew::study

namespace hew::study {
namespace {

// `solve --thesis-table`: one row per method solved, and the thesis' reading of its tables
// as a verdict computed from those rows.
TEST(ResidualTables, RowsPerMethodAndTheThesisReading) {
  std::mt19937 rng(5);
  const Rigid3 gripperFromCamera(geometry::rotationFromAxisAngle(randomDirection(rng), 0.5),
                                 Eigen::Vector3d(0.05, 0.02, 0.1));
  const Rigid3 baseFromTarget(geometry::rotationFromAxisAngle(randomDirection(rng), 1.0),
                              Eigen::Vector3d(0.6, 0.1, 0.2));
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<handeye::PoseSample> samples;
  for (int i = 0; i < 8; ++i) {
    const Rigid3 baseFromGripper(geometry::rotationFromAxisAngle(randomDirection(rng), 0.6),
                                 Eigen::Vector3d(0.3, 0.0, 0.4) + 0.1 * randomDirection(rng));
    const Rigid3 exact = (baseFromGripper * gripperFromCamera).inverse() * baseFromTarget;
    samples.push_back(
        {std::to_string(i), baseFromGripper,
         Rigid3(exact.rotation(),
                exact.translation() + 0.001 * Eigen::Vector3d(g(rng), g(rng), g(rng)))});
  }
  handeye::HandEyeOptions o;
  o.motions = handeye::MotionSet::First;
  o.methods = {handeye::Method::TsaiLenz, handeye::Method::Quaternion, handeye::Method::Nonlinear};
  o.validate = false;
  const auto report = handeye::solveHandEye(samples, o);
  ASSERT_TRUE(report) << report.status().message();
  const std::string table = handEyeResidualTable(*report, "AX = XB");
  EXPECT_NE(table.find("AX = XB, 7 motions (first)"), std::string::npos) << table;
  for (const char* m : {"| tsai-lenz |", "| quaternion |", "| nonlinear |"})
    EXPECT_NE(table.find(m), std::string::npos) << m << "\n" << table;
  EXPECT_NE(table.find("\"the nonlinear method gives the most precise translation\""),
            std::string::npos)
      << table;
  handeye::RobotWorldOptions rw;
  const auto world = handeye::solveRobotWorld(samples, rw);
  ASSERT_TRUE(world) << world.status().message();
  const std::string rwTable = robotWorldResidualTable(*world);
  EXPECT_NE(rwTable.find("| zhuang-linear |"), std::string::npos) << rwTable;
  EXPECT_NE(rwTable.find("Tab. 2.4–2.5"), std::string::npos) << rwTable;
}

}  // namespace
}  // namespace hew::study
