// The section 4.10 study's outputs (PoseStudy.h): the summary and the CSV files are pure
// functions of the numbers, every figure/table group of chapter 4 has a row, and the
// verdicts follow the numbers (changing them changes the verdict).
#include "pose/PoseStudy.h"
#include "pose/PoseStudySummary.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace hew::pose {
namespace {

const PoseStudyTables& quickTables() {
  static const PoseStudyTables tables = [] {
    NullProgress progress;
    auto t = runPoseStudy(PoseStudyOptions::quick(), progress, StopToken());
    EXPECT_TRUE(t) << t.status().message();
    return t ? *t : PoseStudyTables{};
  }();
  return tables;
}

TEST(PoseStudy, SummaryIsAPureFunctionOfTheNumbers) {
  const PoseStudyTables& t = quickTables();
  ASSERT_FALSE(t.summaryMarkdown.empty());
  EXPECT_EQ(t.summaryMarkdown, poseStudySummary(t.numbers));
  EXPECT_EQ(poseStudySummary(t.numbers), poseStudySummary(PoseStudyNumbers(t.numbers)));
  EXPECT_EQ(t.accuracyCsv, accuracyCsv(t.numbers));
  EXPECT_EQ(t.convergenceCsv, convergenceCsv(t.numbers));
  EXPECT_EQ(t.coplanarCsv, coplanarCsv(t.numbers));
  EXPECT_EQ(t.ambiguityCsv, ambiguityCsv(t.numbers));
  EXPECT_EQ(t.iterationsCsv, iterationsCsv(t.numbers));
  // A README section: no top-level heading.
  EXPECT_NE(t.summaryMarkdown.rfind("# ", 0), 0u);
  EXPECT_EQ(t.summaryMarkdown.find("\n# "), std::string::npos);
}

TEST(PoseStudy, SameSeedSameSummary) {
  NullProgress progress;
  const auto again = runPoseStudy(PoseStudyOptions::quick(), progress, StopToken());
  ASSERT_TRUE(again);
  EXPECT_EQ(again->summaryMarkdown, quickTables().summaryMarkdown);
}

TEST(PoseStudy, EveryChapterFourGroupHasAVerdict) {
  const std::vector<PoseStudyClaim> claims = poseStudyClaims(quickTables().numbers);
  std::set<std::string> ids;
  for (const char* group : {"Fig. 4.12", "Fig. 4.13", "Fig. 4.14", "Fig. 4.15", "Fig. 4.16",
                            "Fig. 4.18", "Fig. 4.19", "Tab. 4.1", "Tab. 4.2", "Tab. 4.3"}) {
    bool found = false;
    for (const PoseStudyClaim& c : claims) found = found || c.figure.rfind(group, 0) == 0;
    EXPECT_TRUE(found) << group;
  }
  for (const PoseStudyClaim& c : claims) {
    EXPECT_TRUE(ids.insert(c.id).second) << "duplicate id " << c.id;
    EXPECT_FALSE(c.claim.empty() || c.protocol.empty() || c.measured.empty()) << c.id;
    const char* word = c.verdict == ClaimVerdict::Reproduced         ? "reproduced"
                       : c.verdict == ClaimVerdict::PartlyReproduced ? "partly reproduced ("
                       : c.verdict == ClaimVerdict::NotReproduced    ? "not reproduced ("
                                                                     : "not testable (";
    EXPECT_EQ(c.verdictText.rfind(word, 0), 0u) << c.id << ": " << c.verdictText;
    EXPECT_NE(quickTables().summaryMarkdown.find(c.verdictText), std::string::npos) << c.id;
  }
}

// Review item 10: a "grows with X" claim on a flat curve is not reproduced; the same rule
// says reproduced when the curve does fall. And §4.7's verdict turns with the paired numbers.
TEST(PoseStudy, VerdictsFollowTheNumbers) {
  PoseStudyNumbers n = quickTables().numbers;
  auto verdict = [&](const char* id) {
    const std::vector<PoseStudyClaim> claims = poseStudyClaims(n);
    const PoseStudyClaim* c = findClaim(claims, id);
    EXPECT_NE(c, nullptr) << id;
    return c ? c->verdict : ClaimVerdict::NotTestable;
  };
  auto setCentreCurve = [&](double nearDeg, double farDeg) {
    for (AccuracyRow& r : n.accuracy)
      if (r.object == "tetrahedron" && r.noise == "centre-15pct" && r.method == "paraperspective")
        r.cell.orientationDeg = nearDeg + (farDeg - nearDeg) * (r.distance - 2) / 24.0;
  };
  setCentreCurve(2.15, 2.07);  // the review's flat curve
  EXPECT_EQ(verdict("fig4.14a-principal-point"), ClaimVerdict::NotReproduced);
  setCentreCurve(2.0, 0.5);
  EXPECT_EQ(verdict("fig4.14a-principal-point"), ClaimVerdict::Reproduced);

  for (PairedRow& p : n.paired) {
    p.meanDifferenceDeg = 0.0;
    p.standardErrorDeg = 0.001;
  }
  EXPECT_EQ(verdict("fig4.12a-orthogonalisation"), ClaimVerdict::NotReproduced);
  for (PairedRow& p : n.paired)
    if (p.object == "tetrahedron" && p.noise == "gauss-1px") p.meanDifferenceDeg = 0.5;
  EXPECT_EQ(verdict("fig4.12a-orthogonalisation"), ClaimVerdict::Reproduced);
  EXPECT_NE(poseStudySummary(n), quickTables().summaryMarkdown);
}

TEST(PoseStudy, OptionsAreChecked) {
  PoseStudyOptions o;
  std::string why;
  EXPECT_TRUE(o.check(&why));
  o.thesisTolerance = 0.0;
  EXPECT_FALSE(o.check(&why));
  o = PoseStudyOptions{};
  o.azimuths = 0;
  EXPECT_FALSE(o.check(&why));
}

}  // namespace
}  // namespace hew::pose
