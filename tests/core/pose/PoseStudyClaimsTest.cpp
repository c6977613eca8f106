// Label slow: the section 4.10 study at 300 rotations and 40 azimuths (fixed seed, a few
// seconds in Release), and the direction of every chapter-4 claim its summary marks
// "reproduced", asserted on the numbers with a margin, so that a regression of the solvers or
// of the study fails here. The margins are set from the measured values (in the comments,
// this seed), not from the verdict rules.
#include "pose/PoseStudy.h"
#include "pose/PoseStudySummary.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

namespace hew::pose {
namespace {

const char* kTetra = "tetrahedron";
const char* kGauss = "gauss-1px";
const char* kWeak = "weak-perspective";
const char* kPara = "paraperspective";
const char* kNonlinear = "nonlinear";

const PoseStudyNumbers& numbers() {
  static const PoseStudyTables tables = [] {
    PoseStudyOptions o;
    o.rotations = 300;
    o.azimuths = 40;
    NullProgress progress;
    auto t = runPoseStudy(o, progress, StopToken());
    EXPECT_TRUE(t) << t.status().message();
    return t ? *t : PoseStudyTables{};
  }();
  return tables.numbers;
}

// The claims this file checks; each must be marked reproduced, and every claim marked
// reproduced must be here.
const std::set<std::string> kCovered = {"fig4.12-weak-equals-para",
                                        "fig4.12b-position-6x",
                                        "fig4.12-nonlinear-best",
                                        "fig4.13-nonlinear-best",
                                        "fig4.15-para-fewer-iterations",
                                        "fig4.15-angle-independence",
                                        "fig4.16-convergence-near",
                                        "fig4.18-facing",
                                        "fig4.18-position",
                                        "fig4.19-far",
                                        "fig4.19-noise",
                                        "fig4.19-weak-equals-para",
                                        "tab4.2-residuals"};

TEST(PoseStudyClaims, EveryReproducedClaimIsCovered) {
  const std::vector<PoseStudyClaim> claims = poseStudyClaims(numbers());
  for (const PoseStudyClaim& c : claims) {
    if (c.verdict == ClaimVerdict::Reproduced)
      EXPECT_TRUE(kCovered.count(c.id)) << c.id << " is reproduced: add its direction here";
    if (kCovered.count(c.id))
      EXPECT_EQ(c.verdict, ClaimVerdict::Reproduced) << c.id << ": " << c.verdictText;
  }
}

double orientation(const char* object, const char* noise, int d, const char* method) {
  return numbers().accuracyCell(object, noise, d, method).orientationDeg;
}

// Fig. 4.12: weak perspective = paraperspective (measured: within 0.1 % everywhere).
TEST(PoseStudyClaims, WeakEqualsParaOnTheTetrahedron) {
  for (int d = 2; d <= 26; d += 2) {
    const PoseStudyCell& w = numbers().accuracyCell(kTetra, kGauss, d, kWeak);
    const PoseStudyCell& p = numbers().accuracyCell(kTetra, kGauss, d, kPara);
    EXPECT_NEAR(w.orientationDeg, p.orientationDeg, 0.02 * p.orientationDeg) << d;
    EXPECT_NEAR(w.positionRel, p.positionRel, 0.02 * p.positionRel) << d;
  }
}

// Fig. 4.12b at 6×: 0.6 % linear, 0.53 % nonlinear (measured 0.61 / 0.53 at 1000 rotations).
TEST(PoseStudyClaims, PositionErrorAtSixTimesTheSize) {
  const double p = 100 * numbers().accuracyCell(kTetra, kGauss, 6, kPara).positionRel;
  const double nl = 100 * numbers().accuracyCell(kTetra, kGauss, 6, kNonlinear).positionRel;
  EXPECT_GT(p, 0.5);
  EXPECT_LT(p, 0.72);
  EXPECT_GT(nl, 0.43);
  EXPECT_LT(nl, 0.63);
  EXPECT_LT(nl, 0.95 * p);
}

// Fig. 4.12a, 4.13a: nonlinear below para at every distance (measured ratio 0.87–0.90).
TEST(PoseStudyClaims, NonlinearIsMostAccurate) {
  for (const char* object : {kTetra, "cube"})
    for (int d = 2; d <= 26; d += 2)
      EXPECT_LT(orientation(object, kGauss, d, kNonlinear),
                0.96 * orientation(object, kGauss, d, kPara))
          << object << " " << d;
}

double iterations(int angle, int d, const char* method) {
  return numbers()
      .convergenceCell(angle, "corner", numbers().thesisTolerance, d, method)
      .iterations;
}

// Fig. 4.15: para fewer at 23° and 30° at every distance (measured: about half of weak's).
TEST(PoseStudyClaims, ParaperspectiveNeedsFewerIterations) {
  for (int angle : {23, 30})
    for (int d = 2; d <= 26; d += 2)
      EXPECT_LT(iterations(angle, d, kPara), 0.8 * iterations(angle, d, kWeak))
          << angle << "° " << d << "×";
}

// Section 4.10.1: para independent of the off-axis angle, weak degrades (+2 % vs +60 %).
TEST(PoseStudyClaims, ParaperspectiveIndependentOfTheOffAxisAngle) {
  auto mean = [](int angle, const char* m) {
    double s = 0;
    for (int d = 2; d <= 26; d += 2) s += iterations(angle, d, m) / 13;
    return s;
  };
  EXPECT_LT(std::abs(mean(35, kPara) / mean(23, kPara) - 1), 0.08);
  EXPECT_GT(mean(35, kWeak) / mean(23, kWeak), 1.35);
}

// Fig. 4.16: at 35° and 2× para converges more often (measured 100 % vs 95 %).
TEST(PoseStudyClaims, ParaperspectiveConvergesMoreOftenNearTheCamera) {
  const double t = numbers().thesisTolerance;
  for (int angle : {30, 35})
    for (int d : {2, 4})
      EXPECT_GE(numbers().convergenceCell(angle, "corner", t, d, kPara).convergedPct(),
                numbers().convergenceCell(angle, "corner", t, d, kWeak).convergedPct());
  EXPECT_GT(numbers().convergenceCell(35, "corner", t, 2, kPara).convergedPct(),
            numbers().convergenceCell(35, "corner", t, 2, kWeak).convergedPct() + 2);
}

// Fig. 4.18: facing errors large, position less sensitive (measured facing/grazing ratios
// 32, 21, 4.3 at 4/8/16× for the orientation, 1.2–1.4 for the position).
TEST(PoseStudyClaims, CoplanarErrorsLargestFacingThePlane) {
  double largest = 0;
  for (int d : {4, 8, 16}) {
    const PoseStudyCell& face = numbers().coplanarCell(d, 90, kPara);
    double graze = 0, grazePosition = 0;
    for (int el : {10, 15, 20}) {
      graze += numbers().coplanarCell(d, el, kPara).orientationDeg / 3;
      grazePosition += numbers().coplanarCell(d, el, kPara).positionRel / 3;
    }
    EXPECT_GT(face.orientationDeg, (d == 16 ? 2 : 10) * graze) << d;
    EXPECT_LT(face.positionRel / grazePosition, 0.6 * face.orientationDeg / graze) << d;
    largest = std::max(largest, face.orientationDeg);
  }
  EXPECT_GT(largest, 5.5);  // measured 7.3° at 16× ("10°" in the thesis)
}

double pct(double noise, int d) {
  double s = 0;
  for (int el = 10; el <= 90; el += 5) s += numbers().ambiguityPct(noise, d, el, kPara) / 17;
  return s;
}

// Fig. 4.19: more ambiguity far away and with more noise (measured 0/0/16 % and 0/1/40 %).
TEST(PoseStudyClaims, AmbiguityGrowsWithDistanceAndNoise) {
  for (double noise : {0.5, 1.0}) EXPECT_GT(pct(noise, 16), pct(noise, 4) + 8) << noise;
  EXPECT_GT(pct(1.0, 16), pct(0.5, 16) + 10);
  for (int d : {4, 8, 16}) EXPECT_GE(pct(1.0, d) + 1, pct(0.5, d)) << d;
}

// Fig. 4.19: with P_0 on the axis weak perspective and paraperspective coincide.
TEST(PoseStudyClaims, OnAxisReferenceMakesBothLinearMethodsCoincide) {
  const AmbiguityAgreement& a = numbers().agreement;
  ASSERT_GT(a.bothSolved, 0.99 * a.trials);
  EXPECT_EQ(a.referenceOnAxis, a.bothSolved);
  EXPECT_GE(a.sameVerdict, 0.995 * a.trials);
  EXPECT_LT(a.meanPoseDifferenceDeg, 0.05);
}

// Tab. 4.1 (marked "partly": its level is matched through the choice of ε): the counts are
// flat over n at the thesis tolerance (measured 5.4–5.6) and well above at the library
// default (measured 10.0–10.3).
TEST(PoseStudyClaims, TableFourOneIterations) {
  const PoseStudyNumbers& n = numbers();
  for (int p = 4; p <= 11; ++p) {
    const double t = n.pointCountCell(p, n.thesisTolerance, kPara).iterations;
    EXPECT_GT(t, 4.8) << p;
    EXPECT_LT(t, 6.2) << p;
    EXPECT_GT(n.pointCountCell(p, n.libraryTolerance, kPara).iterations, t + 3) << p;
  }
}

// Tab. 4.2: P_0's residual 0 for the linear methods, weak = para, close to nonlinear
// (measured, mean over the elevations: 0.216 / 0.216 / 0.182 px).
TEST(PoseStudyClaims, TableFourTwoResiduals) {
  const PoseStudyNumbers& n = numbers();
  double para = 0, nonlinear = 0;
  for (int el : {30, 60, 80}) {
    const PoseStudyCell& w = n.coplanarIterationCell(el, n.libraryTolerance, kWeak);
    const PoseStudyCell& p = n.coplanarIterationCell(el, n.libraryTolerance, kPara);
    const PoseStudyCell& nl = n.coplanarIterationCell(el, n.libraryTolerance, kNonlinear);
    EXPECT_LT(w.referenceResidualPx, 1e-9) << el;
    EXPECT_LT(p.referenceResidualPx, 1e-9) << el;
    EXPECT_NEAR(w.residualPx, p.residualPx, 0.02 * p.residualPx) << el;
    EXPECT_GT(p.residualPx, nl.residualPx) << el;  // nonlinear minimises the residual
    EXPECT_LT(p.residualPx, 1.5 * nl.residualPx) << el;
    para += p.residualPx;
    nonlinear += nl.residualPx;
  }
  EXPECT_LT(para, 1.24 * nonlinear);
}

}  // namespace
}  // namespace hew::pose
