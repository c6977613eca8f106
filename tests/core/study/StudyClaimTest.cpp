// The thesis' chapter 2 claims, each asserted on its study at a fixed seed and a few hundred
// trials (label slow): a change that turns a reproduced claim around fails CI. The verdicts
// are those the README's generated tables print for the full studies (tools/
// update-study-tables.sh); the trials here are fewer, the direction is the same.
#include "study/HandEyeStudy.h"
#include "study/ProjectionStudy.h"
#include "study/RobotWorldStudy.h"

#include <gtest/gtest.h>

#include <map>

namespace hew::study {
namespace {

std::map<std::string, ThesisClaim> byId(const std::vector<ThesisClaim>& claims) {
  std::map<std::string, ThesisClaim> m;
  for (const auto& c : claims) m[c.id] = c;
  return m;
}

void expectVerdict(const std::map<std::string, ThesisClaim>& claims, const std::string& id,
                   ClaimVerdict expected) {
  const auto it = claims.find(id);
  ASSERT_NE(it, claims.end()) << id;
  EXPECT_EQ(claimVerdictName(it->second.verdict), std::string(claimVerdictName(expected)))
      << id << ": " << it->second.measured;
}

std::map<std::string, ThesisClaim> handEyeClaims(HandEyeProtocol protocol) {
  HandEyeStudyOptions o;
  o.trials = 300;
  o.protocols = {protocol};
  NullProgress progress;
  const auto rows = runHandEyeStudy(o, progress, StopToken());
  EXPECT_TRUE(rows) << rows.status().message();
  if (!rows) return {};
  return byId(handEyeThesisClaims(*rows, protocol));
}

// On both protocols: the nonlinear method is the most stable at n = 2 and its advantage
// grows with n (reproduced); the size of the printed gaps is not (fig. 2.9b: ratio 0.97 on
// the thesis' protocol where the thesis prints 0.77; fig. 2.12 at n = 4: 0.71 against 0.62);
// the printed λ1 = λ2 = 1 (mm) loses to the two-step methods at n = 2 (28.7 % against 10.5 %).
void expectSection28(const std::map<std::string, ThesisClaim>& c) {
  expectVerdict(c, "2.8-2.11/nonlinear-most-stable", ClaimVerdict::Reproduced);
  expectVerdict(c, "2.8-2.11/tsai-equals-analytic", ClaimVerdict::Reproduced);
  expectVerdict(c, "2.8-2.11/gain-larger-precise-translations", ClaimVerdict::Reproduced);
  expectVerdict(c, "2.9b/nonlinear-5.8-vs-7.5", ClaimVerdict::PartlyReproduced);
  expectVerdict(c, "2.9b/thesis-weights", ClaimVerdict::NotReproduced);
  expectVerdict(c, "2.12/n4-4-vs-6.5", ClaimVerdict::PartlyReproduced);
  expectVerdict(c, "2.12/errors-fall-gap-grows", ClaimVerdict::Reproduced);
}

TEST(ThesisClaims, HandEyeSection28OnTheThesisProtocol) {
  expectSection28(handEyeClaims(HandEyeProtocol::Positions));
}

TEST(ThesisClaims, HandEyeSection28OnTheProjectProtocol) {
  expectSection28(handEyeClaims(HandEyeProtocol::Motions));
}

TEST(ThesisClaims, RobotWorldSection2103) {
  RobotWorldStudyOptions o;
  o.trials = 200;  // the thesis: 500
  NullProgress progress;
  const auto rows = runRobotWorldStudy(o, progress, StopToken());
  ASSERT_TRUE(rows) << rows.status().message();
  const auto c = byId(robotWorldThesisClaims(*rows));
  // Fig. 2.16: in rotation at every point, in translation not at one (the mean X translation
  // error at 4 %, pulled by a few configurations).
  expectVerdict(c, "2.16/nonlinear-beats-linear", ClaimVerdict::PartlyReproduced);
  expectVerdict(c, "2.17/nonlinear-beats-linear", ClaimVerdict::Reproduced);
  expectVerdict(c, "2.18/nonlinear-beats-linear", ClaimVerdict::Reproduced);
  expectVerdict(c, "2.19/nonlinear-beats-linear", ClaimVerdict::Reproduced);
  expectVerdict(c, "2.18/errors-fall-with-n", ClaimVerdict::Reproduced);
  expectVerdict(c, "2.19/errors-fall-with-n", ClaimVerdict::Reproduced);
}

TEST(ThesisClaims, ProjectionTables22And23) {
  ProjectionStudyOptions o;
  o.trials = 100;
  NullProgress progress;
  const auto rows = runProjectionStudy(o, progress, StopToken());
  ASSERT_TRUE(rows) << rows.status().message();
  expectVerdict(byId(projectionThesisClaims(*rows)), "2.2-2.3/projective-more-accurate",
                ClaimVerdict::Reproduced);
}

}  // namespace
}  // namespace hew::study
