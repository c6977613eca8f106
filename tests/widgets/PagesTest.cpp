// Widget tests (label gui) of the self-calibration and visual-servoing pages (issues 13, 14):
// a real MainWindow under Xvfb, each page driven through its widgets to Done, the numbers it
// shows checked against the core run on the same input (the same core functions the
// `selfcalibrate` and `servo --sim` commands call), a running job cancelled back to Idle,
// the mode switch by keyboard. HEW_SCREENSHOT_DIR=/path writes screenshots of the window.
#include "VispSession.h"
#include "geometry/Rotation.h"
#include "gui/MainWindow.h"
#include "gui/SelfCalibPanel.h"
#include "gui/ServoPanel.h"
#include "selfcalib/SelfCalibInput.h"
#include "servo/ServoSimulation.h"
#include "widgets/VtkView.h"

#include <QApplication>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QProcess>
#include <QPushButton>
#include <QScreen>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using namespace hew;

namespace {

// The servo page set for a slow run (g = 0.05 needs about 2000 rendered images), so that it is
// still running while a test pauses or stops it.
gui::ServoPanel* slowServo(gui::MainWindow& w) {
  w.findChild<QDoubleSpinBox*>("servoGain")->setValue(0.05);
  w.findChild<QSpinBox*>("servoMaxIterations")->setValue(100000);
  w.findChild<QComboBox*>("servoSensor")->setCurrentIndex(1);
  return w.servoPanel();
}

// The window at the screen's size (a page has no docks to widen it), after every visible
// VTK view has drawn its latest frame.
void screenshot(QWidget* w, const QString& name) {
  const QString dir = qEnvironmentVariable("HEW_SCREENSHOT_DIR");
  if (dir.isEmpty()) return;
  const QSize size = w->screen()->size();
  w->resize(w->screen()->availableGeometry().size());
  QTest::qWait(200);
  for (auto* v : w->findChildren<widgets::VtkView*>())
    if (v->isVisible()) v->renderNow();
  QTest::qWait(200);
  w->grab().save(QString("%1/%2-%3x%4.png").arg(dir, name).arg(size.width()).arg(size.height()));
}

// One screenshot per tab of the tab widget `tabs`, the current tab first (names in order).
void screenshotTabs(gui::MainWindow& w, const char* tabs, const std::vector<QString>& names) {
  auto* t = w.findChild<QTabWidget*>(tabs);
  for (size_t k = 0; k < names.size(); ++k) {
    if (k > 0) t->setCurrentIndex(static_cast<int>(k));
    screenshot(&w, names[k]);
  }
}

// The window filling the screen (Xvfb has no window manager to maximise it).
// Active, so that its shortcuts take key presses.
bool showFullSize(gui::MainWindow& w) {
  w.move(0, 0);
  w.resize(w.screen()->availableGeometry().size());
  w.show();
  w.activateWindow();
  return QTest::qWaitForWindowActive(&w);
}

bool visibleDocks(gui::MainWindow& w) {
  for (auto* d : w.findChildren<QDockWidget*>())
    if (d->isVisible()) return true;
  return false;
}

}  // namespace

class PagesTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    qputenv("HEW_NO_DIALOGS", "1");
    QStandardPaths::setTestModeEnabled(true);
  }

  void keyboardSwitchesPagesAndKeepsTheDocks() {
    gui::MainWindow w;
    QVERIFY(showFullSize(w));
    QVERIFY(visibleDocks(w));
    QTest::keyClick(&w, Qt::Key_2, Qt::ControlModifier);
    QCOMPARE(w.page(), gui::Page::SelfCalibration);
    QVERIFY(!visibleDocks(w));
    QTest::keyClick(&w, Qt::Key_3, Qt::ControlModifier);
    QCOMPARE(w.page(), gui::Page::Servo);
    QTest::keyClick(&w, Qt::Key_1, Qt::ControlModifier);
    QCOMPARE(w.page(), gui::Page::HandEye);
    QVERIFY(visibleDocks(w));
  }

  void selfCalibrationSyntheticMatchesTheCore() {
    gui::MainWindow w;
    QVERIFY(showFullSize(w));
    w.showPage(gui::Page::SelfCalibration);
    gui::SelfCalibPanel* page = w.selfCalibPanel();
    QSignalSpy finished(page, &gui::SelfCalibPanel::runFinished);
    QTest::keyClick(&w, Qt::Key_F5);  // F5 runs the current page
    QCOMPARE(page->jobRunner()->state(), gui::JobState::Running);
    QVERIFY(finished.wait(240000));
    QCOMPARE(finished.at(0).at(0).toBool(), true);
    QCOMPARE(page->jobRunner()->state(), gui::JobState::Done);
    const auto shown = page->outcome();
    QVERIFY(shown);

    // The core on the same input, as `selfcalibrate` would run it.
    const selfcalib::SelfCalibInput in = selfcalib::syntheticInput(page->sceneOptions());
    const selfcalib::SelfCalibOptions o = selfcalib::selfCalibOptionsFor(in, page->settings());
    NullProgress progress;
    auto r = selfcalib::runSelfCalibration(o, in.tracks, in.baseFromGripper, progress, StopToken());
    QVERIFY2(r.hasValue(), r.status().message().c_str());
    const auto& got = shown->result;
    QVERIFY((got.intrinsics.vector() - r->intrinsics.vector()).norm() < 1e-6);
    QVERIFY((got.cameraFromGripper.matrix() - r->cameraFromGripper.matrix()).norm() < 1e-9);
    QCOMPARE(got.perImageRmsPx.size(), r->perImageRmsPx.size());
    // The numbers on the page are the core's.
    const QString text = page->resultText();
    for (double v :
         {r->intrinsics.alphaU, r->intrinsics.alphaV, r->intrinsics.uc, r->intrinsics.vc})
      QVERIFY2(text.contains(QString::number(v, 'f', 2)), qPrintable(QString::number(v, 'f', 2)));
    QVERIFY(text.contains(QString::number(r->rmsPx, 'f', 3)));
    QVERIFY(text.contains("camera_from_gripper"));
    QVERIFY(text.contains("gripper_from_camera"));
    const auto cmp = selfcalib::compareToTruth(in, *r);
    QVERIFY(cmp.has_value());
    QVERIFY(text.contains(QString::number(cmp->rotationErrorDeg, 'f', 4)));
    QVERIFY(text.contains(QString::number(cmp->translationErrorMm, 'f', 3)));
    // 0.2 px noise, 7 positions: the bounds for 0.5 px hold.
    QVERIFY(cmp->intrinsicsErrorPercent.alphaU < 2.0 && cmp->intrinsicsErrorPercent.alphaV < 2.0);
    QVERIFY(cmp->rotationErrorDeg < 1.0 && cmp->translationErrorMm < 5.0);
    QTRY_VERIFY(w.findChild<QWidget*>("selfCalibScene")->isVisible());
    screenshotTabs(w, "selfCalibViews",
                   {"selfcalib-synthetic", "selfcalib-residuals", "selfcalib-tracks"});
  }

  void selfCalibrationOfTheVispSessionMatchesTheCore() {
    // The real ViSP Franka set with its chessboard corners as anonymous tracks, imported and
    // calibrated with the target by the command line, so that the page shows both.
    QTemporaryDir dir;
    const QString session = dir.filePath("visp.json");
    if (!testdata::vispDatasetPresent())
      QSKIP("../shared/datasets/visp-franka-eye-in-hand is not here");
    QCOMPARE(testdata::importVispSession(session), 0);
    QCOMPARE(QProcess::execute(HEW_WORKBENCH_EXE, {"calibrate", session}), 0);
    gui::MainWindow w;
    QVERIFY(showFullSize(w));
    w.showPage(gui::Page::SelfCalibration);
    gui::SelfCalibPanel* page = w.selfCalibPanel();
    page->setSessionPath(session);
    QSignalSpy finished(page, &gui::SelfCalibPanel::runFinished);
    QTest::mouseClick(w.findChild<QPushButton*>("selfCalibRun"), Qt::LeftButton);
    QVERIFY(finished.wait(240000));
    QVERIFY2(finished.at(0).at(0).toBool(), qPrintable(page->resultText()));
    QCOMPARE(page->jobRunner()->state(), gui::JobState::Done);

    NullProgress progress;
    auto in =
        selfcalib::loadSessionInput(session.toStdString(), "target-corners", progress, StopToken());
    QVERIFY2(in.hasValue(), in.status().message().c_str());
    const selfcalib::SelfCalibOptions o = selfcalib::selfCalibOptionsFor(*in, page->settings());
    auto r =
        selfcalib::runSelfCalibration(o, in->tracks, in->baseFromGripper, progress, StopToken());
    QVERIFY2(r.hasValue(), r.status().message().c_str());
    const auto& got = page->outcome()->result;
    QCOMPARE(QString::fromStdString(got.path), QString::fromStdString(r->path));
    QVERIFY((got.intrinsics.vector() - r->intrinsics.vector()).norm() < 1e-6);
    QVERIFY((got.cameraFromGripper.matrix() - r->cameraFromGripper.matrix()).norm() < 1e-9);
    const QString text = page->resultText();
    QVERIFY(text.contains(QString::number(r->intrinsics.alphaV, 'f', 2)));
    QVERIFY(text.contains("target-based"));
    const auto cmp = selfcalib::compareToTruth(*in, *r);
    QVERIFY(cmp && !cmp->againstTruth && cmp->hasCameraFromGripper);
    QVERIFY(text.contains(QString::number(cmp->rotationErrorDeg, 'f', 4)));
    screenshot(&w, "selfcalib-visp");
    w.findChild<QTabWidget*>("selfCalibViews")->setCurrentIndex(2);
    w.findChild<QSpinBox*>("selfCalibImageIndex")->setValue(3);
    QTest::qWait(500);  // the image is decoded in a worker
    screenshot(&w, "selfcalib-visp-tracks");
  }

  void selfCalibrationRefusesParallelAxes() {
    gui::MainWindow w;
    w.showPage(gui::Page::SelfCalibration);
    gui::SelfCalibPanel* page = w.selfCalibPanel();
    w.findChild<QComboBox*>("selfCalibMotions")->setCurrentIndex(1);  // SCARA motions
    QSignalSpy finished(page, &gui::SelfCalibPanel::runFinished);
    page->run();
    QVERIFY(finished.wait(120000));
    QCOMPARE(finished.at(0).at(0).toBool(), false);
    QCOMPARE(page->jobRunner()->state(), gui::JobState::Failed);
    QVERIFY(!page->outcome());
    QVERIFY2(page->resultText().contains("refused"), qPrintable(page->resultText()));
    QVERIFY2(page->resultText().contains("axis") || page->resultText().contains("axes"),
             qPrintable(page->resultText()));
  }

  void selfCalibrationCancelReturnsToIdle() {
    gui::MainWindow w;
    w.showPage(gui::Page::SelfCalibration);
    gui::SelfCalibPanel* page = w.selfCalibPanel();
    QSignalSpy finished(page, &gui::SelfCalibPanel::runFinished);
    page->run();
    QCOMPARE(page->jobRunner()->state(), gui::JobState::Running);
    page->cancel();
    QCOMPARE(page->jobRunner()->state(), gui::JobState::Cancelling);
    QVERIFY(finished.wait(120000));
    QCOMPARE(page->jobRunner()->state(), gui::JobState::Idle);
    QVERIFY(!page->outcome());
    QVERIFY(w.findChild<QPushButton*>("selfCalibRun")->isEnabled());
  }

  void servoRunMatchesTheCore() {
    gui::MainWindow w;
    QVERIFY(showFullSize(w));
    QTest::keyClick(&w, Qt::Key_3, Qt::ControlModifier);
    gui::ServoPanel* page = w.servoPanel();
    w.findChild<QComboBox*>("servoErrorCase")->setCurrentIndex(5);  // f: all errors together
    QSignalSpy finished(page, &gui::ServoPanel::runFinished);
    QTest::mouseClick(w.findChild<QPushButton*>("servoStart"), Qt::LeftButton);
    QVERIFY(finished.wait(120000));
    QCOMPARE(page->jobRunner()->state(), gui::JobState::Done);
    const gui::ServoTrace shown = page->trace();

    // The core on the same options, as `servo --sim` runs it.
    auto sim = servo::ServoSimulation::create(page->simOptions());
    QVERIFY2(sim.hasValue(), sim.status().message().c_str());
    NullProgress progress;
    QVERIFY((*sim)->run(progress, StopToken()).isOk());
    QCOMPARE(shown.converged, (*sim)->converged());
    QVERIFY(shown.converged);
    QCOMPARE(shown.iterations, (*sim)->iterations());
    QCOMPARE(shown.steps.size(), (*sim)->steps().size());
    QCOMPARE(shown.finalErrorPx, (*sim)->finalErrorPx());
    QVERIFY(shown.finalErrorPx < page->simOptions().servo.tolerancePx);
    const QString summary = page->summaryText();
    QVERIFY2(summary.contains(QString::number((*sim)->finalErrorPx(), 'f', 4)),
             qPrintable(summary));
    QVERIFY2(summary.contains(QString("after %1 iterations").arg((*sim)->iterations())),
             qPrintable(summary));
    screenshotTabs(w, "servoCharts",
                   {"servo-case-f", "servo-case-f-components", "servo-case-f-3d"});
  }

  void servoPauseHoldsTheLoopAndStepAdvancesItByOne() {
    gui::MainWindow w;
    QVERIFY(showFullSize(w));
    w.showPage(gui::Page::Servo);
    gui::ServoPanel* page = slowServo(w);
    QSignalSpy finished(page, &gui::ServoPanel::runFinished);
    page->start();
    QTRY_VERIFY(page->trace().steps.size() >= 3);
    QTest::mouseClick(w.findChild<QPushButton*>("servoPause"), Qt::LeftButton);
    QVERIFY(page->isPaused());
    // The step under way when Pause was pressed may still land: wait until the count holds.
    size_t held = page->trace().steps.size();
    for (int k = 0; k < 20; ++k) {
      QTest::qWait(300);
      const size_t now = page->trace().steps.size();
      if (now == held) break;
      held = now;
    }
    QTest::qWait(400);
    QCOMPARE(page->trace().steps.size(), held);  // held: no step while paused
    QCOMPARE(page->jobRunner()->state(), gui::JobState::Running);
    auto* step = w.findChild<QPushButton*>("servoStep");
    QVERIFY(step->isEnabled());
    // The 3D tab follows the gripper while the run goes (here: held by the pause).
    w.findChild<QTabWidget*>("servoCharts")->setCurrentIndex(2);
    QTest::mouseClick(step, Qt::LeftButton);
    QTRY_COMPARE(page->trace().steps.size(), held + 1);
    QTest::qWait(700);
    screenshot(&w, "servo-paused-3d");
    QTest::qWait(300);
    QCOMPARE(page->trace().steps.size(), held + 1);  // one step, then held again
    QTest::mouseClick(w.findChild<QPushButton*>("servoPause"), Qt::LeftButton);  // resume
    QVERIFY(!page->isPaused());
    QTRY_VERIFY(page->trace().steps.size() > held + 5);
    QTest::mouseClick(w.findChild<QPushButton*>("servoStop"), Qt::LeftButton);
    QVERIFY(finished.wait(60000));
    QCOMPARE(page->jobRunner()->state(), gui::JobState::Idle);
  }

  void servoStopReturnsToIdle() {
    gui::MainWindow w;
    QVERIFY(showFullSize(w));
    w.showPage(gui::Page::Servo);
    gui::ServoPanel* page = slowServo(w);
    QSignalSpy finished(page, &gui::ServoPanel::runFinished);
    page->start();
    QCOMPARE(page->jobRunner()->state(), gui::JobState::Running);
    // The page shows the run while it goes (the timer reads the worker's trace).
    QTRY_VERIFY(page->trace().steps.size() >= 5);
    QCOMPARE(page->jobRunner()->state(), gui::JobState::Running);
    screenshot(&w, "servo-running");
    QTest::mouseClick(w.findChild<QPushButton*>("servoStop"), Qt::LeftButton);
    QVERIFY(finished.wait(120000));
    QCOMPARE(finished.at(0).at(0).toBool(), false);
    QCOMPARE(page->jobRunner()->state(), gui::JobState::Idle);
    const gui::ServoTrace t = page->trace();
    QVERIFY(!t.converged);
    QVERIFY(t.steps.size() >= 5);  // what ran before the stop is kept and shown
    QCOMPARE(static_cast<int>(t.steps.size()), t.iterations);  // each image sent a command
    QVERIFY(page->summaryText().contains("Stopped"));
    QVERIFY(w.findChild<QPushButton*>("servoStart")->isEnabled());
  }
};

QTEST_MAIN(PagesTest)
#include "PagesTest.moc"
