// Image tests (label render): the 3D scene and the plots rendered offscreen through the EGL
// path at a fixed size, compared with baseline PNGs in tests/widgets/baselines.
//
// Tolerance: a pixel differs when any channel differs by more than 24/255; the test fails
// when more than 1.0 % of the pixels differ. That absorbs llvmpipe/FreeType rounding between
// Mesa versions and CPU feature sets, while a missing or moved frame, board, label or plot
// line changes far more pixels (a missing sample marker alone is ~0.3 %, a missing legend
// ~4 %). On failure the produced image is written next to the baseline as
// <name>.actual.png, with <name>.diff.png marking the differing pixels in red.
// Regenerate baselines: HEW_UPDATE_BASELINES=1 ./RenderTest
#include "SyntheticSamples.h"
#include "handeye/HandEye.h"
#include "jobs/Calibration.h"
#include "widgets/OffscreenRenderer.h"
#include "widgets/SnapshotFactory.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QImage>
#include <gtest/gtest.h>

#include <cstdlib>

namespace {

using namespace hew;

const QString kBaselines = QStringLiteral(HEW_SOURCE_DIR "/tests/widgets/baselines/");
// One sample marker covers about 0.3 % of an 800×600 scene; a tolerance below that.
constexpr double kMaxDifferingFraction = 0.002;

// The session and its result must outlive the snapshot's construction only.
widgets::SceneSnapshot solvedSnapshot(int count, session::CalibrationResult* keep) {
  testdata::SyntheticOptions so;
  so.count = count;
  const session::Session s = testdata::syntheticSession(so);
  NullProgress progress;
  auto result = jobs::solveSession(s, s.settings, progress, StopToken());
  EXPECT_TRUE(result.hasValue()) << result.status().toString();
  if (result.hasValue()) *keep = *result;
  // Measured solve times vary from run to run: the plots get fixed ones.
  if (keep->report)
    for (size_t i = 0; i < keep->report->results.size(); ++i)
      keep->report->results[i].timeUs = 1000.0 * static_cast<double>(i + 1);
  widgets::SnapshotInput in;
  in.session = &s;
  in.title = "synthetic eye-in-hand, " + std::to_string(count) + " samples";
  in.result = result.hasValue() ? keep : nullptr;
  in.selectedSample = 2;
  return widgets::makeSnapshot(in);
}

struct Comparison {
  double differingFraction = 1.0;
  QImage diff;
};

Comparison compareImages(const QImage& a0, const QImage& b0) {
  Comparison c;
  if (a0.size() != b0.size()) return c;
  const QImage a = a0.convertToFormat(QImage::Format_RGB888),
               b = b0.convertToFormat(QImage::Format_RGB888);
  c.diff = a.copy();
  long long differing = 0;
  for (int y = 0; y < a.height(); ++y) {
    const uchar* pa = a.constScanLine(y);
    const uchar* pb = b.constScanLine(y);
    uchar* pd = c.diff.scanLine(y);
    for (int x = 0; x < a.width(); ++x) {
      int d = 0;
      for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(pa[3 * x + k] - pb[3 * x + k]));
      if (d > 24) {
        ++differing;
        pd[3 * x] = 255;
        pd[3 * x + 1] = 0;
        pd[3 * x + 2] = 0;
      }
    }
  }
  c.differingFraction =
      static_cast<double>(differing) / (static_cast<double>(a.width()) * a.height());
  return c;
}

void checkAgainstBaseline(const QImage& produced, const QString& name) {
  ASSERT_FALSE(produced.isNull());
  const QString baseline = kBaselines + name + ".png";
  if (std::getenv("HEW_UPDATE_BASELINES") != nullptr) {
    ASSERT_TRUE(produced.save(baseline));
    return;
  }
  QImage expected(baseline);
  ASSERT_FALSE(expected.isNull()) << "missing baseline " << baseline.toStdString()
                                  << " (run with HEW_UPDATE_BASELINES=1 to create it)";
  const Comparison c = compareImages(produced, expected);
  // Outputs go to the build tree (the test's working directory), never the sources.
  const QString out = QDir::current().filePath("render-test-output/");
  QDir().mkpath(out);
  produced.save(out + name + ".actual.png");
  if (c.differingFraction > kMaxDifferingFraction && !c.diff.isNull())
    c.diff.save(out + name + ".diff.png");
  EXPECT_LE(c.differingFraction, kMaxDifferingFraction)
      << name.toStdString() << ": " << 100.0 * c.differingFraction
      << " % of the pixels differ; produced image in " << (out + name + ".actual.png").toStdString()
      << " (HEW_UPDATE_BASELINES=1 regenerates the baselines)";
}

class RenderTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    widgets::quietVtkOutput();
    std::string why;
    renderer_ = widgets::OffscreenRenderer::create(&why).release();
    ASSERT_NE(renderer_, nullptr) << why;
  }
  static void TearDownTestSuite() {
    delete renderer_;
    renderer_ = nullptr;
  }
  static widgets::OffscreenRenderer* renderer_;
};
widgets::OffscreenRenderer* RenderTest::renderer_ = nullptr;

TEST_F(RenderTest, SceneMatchesBaseline) {
  ASSERT_NE(renderer_, nullptr);
  session::CalibrationResult report;
  const auto snap = solvedSnapshot(15, &report);
  auto image = renderer_->renderScene(snap, 800, 600);
  ASSERT_TRUE(image.hasValue()) << image.status().toString();
  checkAgainstBaseline(*image, "scene_800x600");
}

TEST_F(RenderTest, ResidualPlotMatchesBaseline) {
  ASSERT_NE(renderer_, nullptr);
  session::CalibrationResult report;
  const auto snap = solvedSnapshot(15, &report);
  auto image = renderer_->renderPlot(widgets::PlotKind::SampleResiduals, snap, 800, 600);
  ASSERT_TRUE(image.hasValue()) << image.status().toString();
  checkAgainstBaseline(*image, "residuals_800x600");
}

TEST_F(RenderTest, InvariantPlotMatchesBaseline) {
  ASSERT_NE(renderer_, nullptr);
  session::CalibrationResult report;
  const auto snap = solvedSnapshot(15, &report);
  auto image = renderer_->renderPlot(widgets::PlotKind::InvariantMismatch, snap, 800, 600);
  ASSERT_TRUE(image.hasValue()) << image.status().toString();
  checkAgainstBaseline(*image, "invariants_800x600");
}

TEST_F(RenderTest, SolverPlotMatchesBaseline) {
  ASSERT_NE(renderer_, nullptr);
  session::CalibrationResult report;
  const auto snap = solvedSnapshot(15, &report);
  auto image = renderer_->renderPlot(widgets::PlotKind::SolverComparison, snap, 800, 400);
  ASSERT_TRUE(image.hasValue()) << image.status().toString();
  checkAgainstBaseline(*image, "solvers_800x400");
}

TEST_F(RenderTest, ReprojectionPlotMatchesBaseline) {
  ASSERT_NE(renderer_, nullptr);
  session::CalibrationResult report;
  const auto snap = solvedSnapshot(15, &report);
  auto image = renderer_->renderPlot(widgets::PlotKind::Reprojection, snap, 800, 400);
  ASSERT_TRUE(image.hasValue()) << image.status().toString();
  checkAgainstBaseline(*image, "reprojection_800x400");
}

TEST_F(RenderTest, OneSampleRecolouredIsCaught) {
  // The tolerance must not hide what the view is for: one sample drawn in another state's
  // colour changes more pixels than it allows.
  ASSERT_NE(renderer_, nullptr);
  session::CalibrationResult report;
  auto snap = solvedSnapshot(15, &report);
  auto before = renderer_->renderScene(snap, 800, 600);
  for (auto& s : snap.samples)
    if (s.state == widgets::SampleState::Good) {
      s.state = widgets::SampleState::OverThreshold;
      break;
    }
  auto after = renderer_->renderScene(snap, 800, 600);
  ASSERT_TRUE(before.hasValue() && after.hasValue());
  EXPECT_GT(compareImages(*before, *after).differingFraction, kMaxDifferingFraction);
}

TEST_F(RenderTest, ImageComparisonDetectsAMissingSample) {
  // The tolerance must not hide a real change: dropping the flagged samples from the scene
  // has to exceed it.
  ASSERT_NE(renderer_, nullptr);
  session::CalibrationResult report;
  auto snap = solvedSnapshot(15, &report);
  auto full = renderer_->renderScene(snap, 800, 600);
  snap.samples.resize(8);
  snap.motions.clear();
  auto fewer = renderer_->renderScene(snap, 800, 600);
  ASSERT_TRUE(full.hasValue() && fewer.hasValue());
  EXPECT_GT(compareImages(*full, *fewer).differingFraction, kMaxDifferingFraction);
}

TEST_F(RenderTest, RenderingIsDeterministic) {
  ASSERT_NE(renderer_, nullptr);
  session::CalibrationResult report;
  const auto snap = solvedSnapshot(15, &report);
  auto a = renderer_->renderPlot(widgets::PlotKind::InvariantMismatch, snap, 640, 480);
  auto b = renderer_->renderPlot(widgets::PlotKind::InvariantMismatch, snap, 640, 480);
  ASSERT_TRUE(a.hasValue() && b.hasValue());
  EXPECT_EQ(compareImages(*a, *b).differingFraction, 0.0);
}

TEST_F(RenderTest, RejectsAbsurdSizes) {
  ASSERT_NE(renderer_, nullptr);
  session::CalibrationResult report;
  const auto snap = solvedSnapshot(15, &report);
  EXPECT_FALSE(renderer_->renderScene(snap, 0, 600).hasValue());
  EXPECT_FALSE(
      renderer_->renderPlot(widgets::PlotKind::SolverComparison, snap, 100000, 10).hasValue());
}

}  // namespace
