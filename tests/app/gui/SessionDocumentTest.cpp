// The GUI's document and its undo commands (app/gui), without a window: every edit changes
// the core Session, undo gives back exactly what was there (the result included), and a
// threshold change re-decides the verdict through core.
#include "../../widgets/SyntheticSamples.h"
#include "gui/DocumentCommands.h"
#include "gui/SessionDocument.h"
#include "jobs/Calibration.h"
#include "session/SessionJson.h"

#include <QCoreApplication>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <gtest/gtest.h>

namespace hew::gui {
namespace {

session::CalibrationResult solve(const session::Session& s) {
  NullProgress progress;
  auto r = jobs::solveSession(s, s.settings, progress, StopToken());
  EXPECT_TRUE(r.hasValue()) << r.status().toString();
  return *r;
}

class SessionDocumentTest : public ::testing::Test {
 protected:
  void SetUp() override {
    doc.adopt(testdata::syntheticSession(), "", "synthetic");
    doc.undoStack()->push(new SetResultCommand(&doc, solve(doc.session())));
  }
  SessionDocument doc;
};

TEST_F(SessionDocumentTest, ExcludeClearsTheResultAndUndoGivesItBack) {
  ASSERT_NE(doc.report(), nullptr);
  const auto before = doc.report()->results[0].handEye;
  QSignalSpy changed(&doc, &SessionDocument::changed);
  doc.undoStack()->push(new SetExcludedCommand(&doc, {2, 5}, true, "blurred"));
  EXPECT_GT(changed.count(), 0);
  EXPECT_EQ(doc.samples()[2].state, session::SampleState::Excluded);
  EXPECT_EQ(doc.samples()[5].reason, "blurred");
  EXPECT_EQ(doc.report(), nullptr);
  doc.undoStack()->undo();
  EXPECT_EQ(doc.samples()[2].state, session::SampleState::Detected);
  EXPECT_TRUE(doc.samples()[2].reason.empty());
  ASSERT_NE(doc.report(), nullptr);
  EXPECT_EQ((doc.report()->results[0].handEye.matrix() - before.matrix()).cwiseAbs().maxCoeff(),
            0.0);
  doc.undoStack()->redo();
  EXPECT_EQ(doc.samples()[5].state, session::SampleState::Excluded);
  // Including again restores what the pipeline had made of the sample.
  doc.undoStack()->push(new SetExcludedCommand(&doc, {5}, false, ""));
  EXPECT_EQ(doc.samples()[5].state, session::SampleState::Detected);
}

TEST_F(SessionDocumentTest, ThresholdsKeepTheResultButReDecideTheVerdict) {
  ASSERT_TRUE(doc.result().has_value());
  // The two corrupted samples of the synthetic set are excluded automatically, and listed.
  EXPECT_EQ(doc.result()->assessment.verdict.outliers.size(), 2u);
  const auto flaggedBefore = doc.result()->assessment.verdict.flagged;
  EXPECT_TRUE(flaggedBefore.empty());
  SolverSettings s = doc.settings();
  s.calibration.invariantAngleToleranceDeg = 90;
  doc.undoStack()->push(new SetSettingsCommand(&doc, s, "Change thresholds"));
  // The invariant tolerance changes what a solve computes: the result is cleared.
  EXPECT_EQ(doc.report(), nullptr);
  doc.undoStack()->undo();
  s = doc.settings();
  s.calibration.maxRotationResidualDeg = 0.001;  // a tolerance no real sample meets
  doc.undoStack()->push(new SetSettingsCommand(&doc, s, "Change thresholds"));
  ASSERT_NE(doc.report(), nullptr);  // tolerances only re-judge the result
  int over = 0;
  for (const auto& a : doc.result()->assessment.samples)
    over += a.verdict == session::SampleVerdict::OverThreshold ? 1 : 0;
  EXPECT_GT(over, 0);
  EXPECT_FALSE(doc.result()->assessment.verdict.passed);
  doc.undoStack()->undo();
  EXPECT_EQ(doc.result()->assessment.verdict.flagged, flaggedBefore);
}

// An automatic exclusion is reversible: keeping the sample (undoable) makes the next solve use
// it; undo gives back the result that had excluded it.
TEST_F(SessionDocumentTest, KeepingAnOutlierIsUndoableAndTheNextSolveUsesIt) {
  ASSERT_TRUE(doc.result().has_value());
  ASSERT_EQ(doc.result()->outliers.size(), 2u);
  const std::string id = doc.result()->outliers[0].id;
  std::vector<session::Sample> samples = doc.samples();
  size_t index = 0;
  for (size_t i = 0; i < samples.size(); ++i)
    if (samples[i].id == id) index = i;
  samples[index].keep = true;
  doc.undoStack()->push(new SetSamplesCommand(&doc, samples, "Keep sample"));
  EXPECT_TRUE(doc.samples()[index].keep);
  EXPECT_EQ(doc.report(), nullptr);  // the result had been computed without it
  const session::CalibrationResult again = solve(doc.session());
  ASSERT_EQ(again.outliers.size(), 1u);
  EXPECT_NE(again.outliers[0].id, id);
  doc.undoStack()->undo();
  EXPECT_FALSE(doc.samples()[index].keep);
  ASSERT_TRUE(doc.result().has_value());
  EXPECT_EQ(doc.result()->outliers.size(), 2u);
}

TEST_F(SessionDocumentTest, SavesTheSessionWithItsResultAndReadsItBack) {
  QTemporaryDir dir;
  const QString file = dir.filePath("session.json");
  ASSERT_TRUE(doc.save(file).isOk());
  EXPECT_FALSE(doc.isModified());
  EXPECT_EQ(doc.filePath(), file);
  auto back = session::loadSession(file.toStdString());
  ASSERT_TRUE(back.hasValue()) << back.status().toString();
  ASSERT_TRUE(back->result && back->result->report);
  EXPECT_EQ(back->result->report->selected, doc.report()->selected);
  EXPECT_EQ(back->samples.size(), doc.samples().size());
  EXPECT_EQ(back->result->assessment.verdict.retakes, doc.result()->assessment.verdict.retakes);
}

TEST_F(SessionDocumentTest, SnapshotShowsWhatCoreDecided) {
  const widgets::SceneSnapshot snap = doc.snapshot(-1);
  ASSERT_EQ(snap.samples.size(), doc.samples().size());
  for (size_t i = 0; i < snap.samples.size(); ++i) {
    EXPECT_EQ(snap.samples[i].state, doc.result()->assessment.samples[i].verdict)
        << snap.samples[i].id;
    EXPECT_EQ(snap.samples[i].reason, doc.result()->assessment.samples[i].reason);
  }
  // The screw axes drawn are the motions the solver used (15 samples: all 105 pairs).
  EXPECT_EQ(snap.motions.size(), doc.report()->diagnostics.invariants.size());
  size_t bad = 0;
  for (const auto& m : snap.motions) bad += m.inconsistent;
  size_t badInReport = 0;
  for (const auto& m : doc.report()->diagnostics.invariants) badInReport += m.inconsistent;
  EXPECT_EQ(bad, badInReport);
  ASSERT_TRUE(snap.gripperFromCamera.has_value());
  EXPECT_FALSE(snap.baseFromCamera.has_value());  // eye-in-hand: only the true frames
}

}  // namespace
}  // namespace hew::gui

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
