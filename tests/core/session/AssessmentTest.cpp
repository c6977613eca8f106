// Sample assessment, the verdict and the result JSON round trip (core/session), on a
// synthetic eye-in-hand session with two corrupted robot poses.
#include "../handeye/SyntheticScene.h"
#include "RigidMatchers.h"
#include "session/Assessment.h"
#include "session/ResultJson.h"
#include "session/SessionJson.h"
#include "session/SessionPipeline.h"

#include <gtest/gtest.h>

#include <random>

namespace hew::session {
namespace {

using geometry::Rigid3;

// 12 noise-free samples, one excluded and one pending; solved() then gives samples s3 and
// s8 large residuals and flags s5 by the screw invariants, as a solve of bad samples would
// (the assessment is tested here, not the solver's robustness to outliers).
Session corruptedSession() {
  std::mt19937 rng(11);
  const Rigid3 x = synth::randomRigid(rng, 3.0, 0.1);
  auto scene = synth::makeScene(rng, 12, x);
  Session s;
  for (size_t i = 0; i < scene.samples.size(); ++i) {
    Sample smp;
    smp.id = "s" + std::to_string(i);
    smp.baseFromGripper = scene.samples[i].baseFromGripper;
    smp.state = SampleState::Detected;
    SamplePose p;
    p.cameraFromTarget = scene.samples[i].cameraFromTarget;
    p.source = "given";
    smp.pose = p;
    s.samples.push_back(smp);
  }
  s.samples.push_back(
      {"excluded", "", s.samples[0].baseFromGripper, SampleState::Excluded, "blurred", {}, {}});
  s.samples.push_back(
      {"pending", "img.png", s.samples[0].baseFromGripper, SampleState::Pending, "", {}, {}});
  return s;
}

// Fixed tolerances on the spread residuals (the prediction errors and the statistical test,
// which would take precedence, are removed: this tests the tolerance rules alone).
CalibrationResult solved(Session& s) {
  s.settings.maxRotationResidualDeg = 0.5;
  s.settings.maxTranslationResidualMm = 2.0;
  CalibrationResult r;
  auto report = handeye::solveHandEye(poseSamples(s), s.settings.handEyeOptions(s.setup));
  EXPECT_TRUE(report.hasValue()) << report.status().toString();
  for (auto& m : report->results) {
    m.predictions.clear();
    m.prediction = {};
  }
  for (size_t k = 0; k < report->sampleIds.size(); ++k)
    for (auto& m : report->results) {
      if (report->sampleIds[k] == "s3") m.spread.rotationDeg[k] = 2.0;
      if (report->sampleIds[k] == "s8") m.spread.translationM[k] = 0.009;
    }
  for (const char* id : {"s5"})
    if (s.find(id) && s.find(id)->state == SampleState::Detected)
      report->diagnostics.inconsistentSamples.push_back(id);
  r.report = *report;
  r.assessment = assessSamples(s, &r, s.settings);
  decideVerdict(r, poseSamples(s).size());
  return r;
}

TEST(Assessment, FlagsTheCorruptedSamplesAndKeepsTheStatesOfTheOthers) {
  Session s = corruptedSession();
  const CalibrationResult r = solved(s);
  ASSERT_EQ(r.assessment.samples.size(), s.samples.size());
  for (size_t i = 0; i < 12; ++i) {
    const auto& a = r.assessment.samples[i];
    ASSERT_TRUE(a.rotationResidualDeg.has_value()) << a.id;
    if (i == 3 || i == 8)
      EXPECT_EQ(a.verdict, SampleVerdict::OverThreshold) << a.id;
    else if (i == 5)
      EXPECT_EQ(a.verdict, SampleVerdict::Inconsistent) << a.id;
    else
      EXPECT_EQ(a.verdict, SampleVerdict::Good) << a.id << ": " << a.reason;
  }
  EXPECT_EQ(r.assessment.samples[12].verdict, SampleVerdict::Excluded);
  EXPECT_EQ(r.assessment.samples[12].reason, "blurred");
  EXPECT_EQ(r.assessment.samples[13].verdict, SampleVerdict::Pending);
  EXPECT_FALSE(r.assessment.samples[13].rotationResidualDeg.has_value());
  EXPECT_FALSE(r.assessment.verdict.passed);
  EXPECT_EQ(r.assessment.verdict.exitCode, 1);
  EXPECT_EQ(r.assessment.verdict.retakes, (std::vector<std::string>{"s3", "s5", "s8"}));
  EXPECT_NE(r.assessment.samples[3].reason.find("rotation residual 2.000 deg > 0.500"),
            std::string::npos)
      << r.assessment.samples[3].reason;
}

TEST(Assessment, ThresholdsDecideTheVerdict) {
  Session s = corruptedSession();
  s.samples[3].state = SampleState::Excluded;
  s.samples[5].state = SampleState::Excluded;
  s.samples[8].state = SampleState::Excluded;
  CalibrationResult r = solved(s);
  EXPECT_TRUE(r.assessment.verdict.passed) << r.assessment.verdict.text;
  EXPECT_EQ(r.assessment.verdict.exitCode, 0);
  // A residual of 1.5 mm passes the default 2 mm and fails a 1 mm threshold.
  auto& best = r.report->results[static_cast<size_t>(r.report->selected)];
  best.spread.translationM[0] = 0.0015;
  r.assessment = assessSamples(s, &r, s.settings);
  decideVerdict(r, 9);
  EXPECT_TRUE(r.assessment.verdict.passed) << r.assessment.verdict.text;
  s.settings.maxTranslationResidualMm = 1.0;
  r.assessment = assessSamples(s, &r, s.settings);
  decideVerdict(r, 12);
  EXPECT_FALSE(r.assessment.verdict.passed);
}

TEST(Assessment, FailedSolvesAreVerdictsWithTheSolversMessage) {
  CalibrationResult r;
  r.degenerate = true;
  r.solveError = "rotation axes of all motions are within 0.10° of each other";
  decideVerdict(r, 5);
  EXPECT_EQ(r.assessment.verdict.exitCode, 1);
  EXPECT_NE(r.assessment.verdict.text.find("degenerate data: rotation axes"), std::string::npos);
  r.degenerate = false;
  decideVerdict(r, 5);
  EXPECT_EQ(r.assessment.verdict.exitCode, 2);
}

TEST(ResultJson, RoundTripIsExact) {
  Session s = corruptedSession();
  CalibrationResult r = solved(s);
  RefinementResult ref;
  ref.handEye = r.report->results[2].handEye;
  ref.world = r.report->results[2].world;
  ref.rmsBeforePx = 0.5;
  ref.rmsAfterPx = 0.25;
  ref.perSampleRmsPx = {0.1, 0.2};
  ref.sampleCount = 2;
  r.refinement = ref;
  const nlohmann::json j = calibrationResultToJson(r, s);
  // Through text, as a file holds it.
  auto back = calibrationResultFromJson(nlohmann::json::parse(j.dump()), s.setup);
  ASSERT_TRUE(back.hasValue()) << back.status().toString();
  ASSERT_TRUE(back->report.has_value());
  EXPECT_EQ(back->report->selected, r.report->selected);
  ASSERT_EQ(back->report->results.size(), r.report->results.size());
  for (size_t m = 0; m < r.report->results.size(); ++m) {
    const auto& a = r.report->results[m];
    const auto& b = back->report->results[m];
    EXPECT_EQ(a.method, b.method);
    EXPECT_EQ((a.handEye.matrix() - b.handEye.matrix()).cwiseAbs().maxCoeff(), 0.0)
        << handeye::methodName(a.method);
    EXPECT_EQ((a.world.matrix() - b.world.matrix()).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ(a.spread.rotationDeg, b.spread.rotationDeg);
    EXPECT_EQ(a.uncertainty.available, b.uncertainty.available);
    EXPECT_EQ((a.uncertainty.covariance - b.uncertainty.covariance).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ(a.motionResiduals.thesis.available, b.motionResiduals.thesis.available);
    EXPECT_EQ(a.motionResiduals.thesis.rotationSumSq, b.motionResiduals.thesis.rotationSumSq);
    EXPECT_EQ(a.motionResiduals.thesis.translationRelative,
              b.motionResiduals.thesis.translationRelative);
  }
  EXPECT_EQ(back->report->diagnostics.invariants.size(), r.report->diagnostics.invariants.size());
  EXPECT_EQ(back->report->diagnostics.inconsistentSamples,
            r.report->diagnostics.inconsistentSamples);
  ASSERT_TRUE(back->refinement.has_value());
  EXPECT_RIGID_NEAR(back->refinement->handEye, ref.handEye, 0.0, 0.0);
  EXPECT_EQ(back->refinement->perSampleRmsPx, ref.perSampleRmsPx);
  EXPECT_EQ(back->assessment.verdict.retakes, r.assessment.verdict.retakes);
  EXPECT_EQ(back->assessment.verdict.exitCode, r.assessment.verdict.exitCode);
  ASSERT_EQ(back->assessment.samples.size(), r.assessment.samples.size());
  for (size_t i = 0; i < r.assessment.samples.size(); ++i) {
    EXPECT_EQ(back->assessment.samples[i].verdict, r.assessment.samples[i].verdict);
    EXPECT_EQ(back->assessment.samples[i].rotationResidualDeg,
              r.assessment.samples[i].rotationResidualDeg);
  }
}

TEST(ResultJson, EyeToHandWritesOnlyTheFramesThatAreTrue) {
  Session s = corruptedSession();
  s.setup = handeye::Setup::EyeToHand;
  auto report = handeye::solveHandEye(poseSamples(s), s.settings.handEyeOptions(s.setup));
  ASSERT_TRUE(report.hasValue());
  const nlohmann::json j = handEyeReportToJson(*report, s.settings.handEyeOptions(s.setup));
  const auto& t = j["results"][0]["transforms"];
  EXPECT_TRUE(t.contains("base_from_camera"));
  EXPECT_TRUE(t.contains("gripper_from_target"));
  EXPECT_FALSE(t.contains("gripper_from_camera"));
  EXPECT_FALSE(t.contains("base_from_target"));
  EXPECT_EQ(j["results"][0]["uncertainty"]["of"], "base_from_camera");
}

TEST(SessionSchema, MigratesSchemaOneSettingsAndResult) {
  // A schema-1 file as `calibrate` and the GUI wrote them: thresholds under notes.workbench,
  // the result as untyped JSON.
  Session s = corruptedSession();
  const CalibrationResult r = solved(s);
  nlohmann::json j = sessionToJson(s);
  j["schema_version"] = 1;
  j.erase("settings");
  j["notes"] = {{"workbench",
                 {{"max_rotation_residual_deg", 0.8},
                  {"max_translation_residual_mm", 3.0},
                  {"motion_set", "consecutive"}}},
                {"kept", "as is"}};
  j["result"] = handEyeReportToJson(*r.report, s.settings.handEyeOptions(s.setup));
  auto back = sessionFromJson(j);
  ASSERT_TRUE(back.hasValue()) << back.status().toString();
  EXPECT_EQ(back->settings.maxRotationResidualDeg, 0.8);
  EXPECT_EQ(back->settings.maxTranslationResidualMm, 3.0);
  EXPECT_EQ(back->settings.motions, handeye::MotionSet::Consecutive);
  EXPECT_FALSE(back->notes.contains("workbench"));
  EXPECT_EQ(back->notes["kept"], "as is");
  ASSERT_TRUE(back->result.has_value());
  ASSERT_TRUE(back->result->report.has_value());
  EXPECT_EQ(back->result->report->selected, r.report->selected);
  // Written back as schema 2 and read again: the same settings and result.
  auto again = sessionFromJson(nlohmann::json::parse(sessionToJson(*back).dump()));
  ASSERT_TRUE(again.hasValue());
  EXPECT_EQ(again->schemaVersion, kSessionSchemaVersion);
  EXPECT_TRUE(again->settings == back->settings);
}

TEST(SessionSchema, RefusesSettingsOfTheWrongTypeWithTheFieldName) {
  nlohmann::json j = sessionToJson(corruptedSession());
  j["settings"]["max_rotation_residual_deg"] = "0.5";
  auto back = sessionFromJson(j);
  ASSERT_FALSE(back.hasValue());
  EXPECT_NE(back.status().message().find("max_rotation_residual_deg"), std::string::npos);
  j = sessionToJson(corruptedSession());
  j["schema_version"] = "2";
  back = sessionFromJson(j);
  ASSERT_FALSE(back.hasValue());
  EXPECT_NE(back.status().message().find("schema_version"), std::string::npos);
  j["schema_version"] = -3;
  EXPECT_FALSE(sessionFromJson(j).hasValue());
}

}  // namespace
}  // namespace hew::session
