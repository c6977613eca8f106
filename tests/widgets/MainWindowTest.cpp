// Widget tests (label gui): a real MainWindow under Xvfb (`xvfb-run -a`, see CMakeLists).
// Open the sample session, solve through the GUI, undo/redo, save and reload, cancel a
// running solve, linked selection, drag-free CSV import. HEW_NO_DIALOGS=1 keeps modal
// dialogs away. HEW_SCREENSHOT_DIR=/path writes screenshots of the window.
#include "CommandLineAnswer.h"
#include "LiveCollect.h"
#include "ProjectCopy.h"
#include "SyntheticSamples.h"
#include "VispSession.h"
#include "acquisition/SimulatedCell.h"
#include "geometry/Rotation.h"
#include "gui/DocumentCommands.h"
#include "gui/GuidedPanel.h"
#include "gui/LiveAcquisition.h"
#include "gui/LivePanel.h"
#include "gui/MainWindow.h"
#include "gui/SolverPanel.h"
#include "session/ResultJson.h"
#include "widgets/PlotView.h"
#include "widgets/SceneView.h"

#include <QAbstractItemModel>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QProcess>
#include <QPushButton>
#include <QScreen>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <QTextBrowser>
#include <nlohmann/json.hpp>

using namespace hew;

namespace {
const QString kSample = QStringLiteral(HEW_SOURCE_DIR "/projects/sample-eye-in-hand");

void screenshot(QWidget* w, const QString& name) {
  const QString dir = qEnvironmentVariable("HEW_SCREENSHOT_DIR");
  if (dir.isEmpty()) return;
  // The window as a technician's screen shows it: maximised to the (Xvfb) screen.
  if (w->isWindow() && w->screen()) w->resize(w->screen()->availableGeometry().size());
  QTest::qWait(400);
  w->grab().save(dir + "/" + name + ".png");
  // What the X server shows (QWidget::grab re-renders the GL widgets; this does not).
  if (QScreen* screen = w->screen())
    screen->grabWindow(w->window()->winId()).save(dir + "/" + name + "-screen.png");
}

using testdata::copyProject;

QString writeSyntheticSession(const QTemporaryDir& dir, int count,
                              std::vector<int> corrupted = {4, 11}) {
  testdata::SyntheticOptions o;
  o.count = count;
  o.corrupted = std::move(corrupted);
  const auto samples = testdata::syntheticSamples(o);
  testdata::writePoseCsv(samples, dir.filePath("robot_poses.csv").toStdString(),
                         dir.filePath("camera_poses.csv").toStdString());
  return dir.path();
}
}  // namespace

class MainWindowTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    qputenv("HEW_NO_DIALOGS", "1");
    QStandardPaths::setTestModeEnabled(true);
  }

  void opensTheSampleSession() {
    gui::MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.openPath(kSample));
    QCOMPARE(w.document()->samples().size(), size_t(12));
    auto* table = w.findChild<QTableView*>("sampleTable");
    QVERIFY(table);
    QCOMPARE(table->model()->rowCount(), 12);
    QCOMPARE(w.snapshot().samples.size(), size_t(12));
    QVERIFY(!w.document()->isModified());
    QSignalSpy painted(w.sceneView(), &widgets::VtkView::firstFrameDrawn);
    QTRY_VERIFY(w.sceneView()->frameCount() > 0);
  }

  void solvesThroughTheGuiWithoutBlocking() {
    gui::MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.openPath(kSample));
    QSignalSpy finished(&w, &gui::MainWindow::solveFinished);
    auto* solve = w.findChild<QPushButton*>("solveButton");
    QVERIFY(solve);
    QTest::mouseClick(solve, Qt::LeftButton);
    // The click returned before the solve ended (the worker runs it): the panel shows running.
    QVERIFY(!solve->isEnabled() || finished.count() == 1);
    QVERIFY(finished.wait(30000));
    QCOMPARE(finished.at(0).at(0).toBool(), true);
    QVERIFY(w.document()->report() != nullptr);
    const auto& r = *w.document()->report();
    QVERIFY(r.selected >= 0);
    // Against the sample session's ground truth (projects/sample-eye-in-hand/truth.json).
    QFile f(kSample + "/truth.json");
    QVERIFY(f.open(QIODevice::ReadOnly));
    const auto truth =
        QJsonDocument::fromJson(f.readAll()).object()["gripper_from_camera"].toObject();
    const auto t = truth["translation_m"].toArray();
    const Eigen::Vector3d trueT(t[0].toDouble(), t[1].toDouble(), t[2].toDouble());
    const auto& x = r.results[static_cast<size_t>(r.selected)].handEye;  // gripper_from_camera
    // Measured 0.66 mm (README); the bound is a small multiple of it.
    QVERIFY2((x.translation() - trueT).norm() < 0.0015,
             "gripper_from_camera translation within 1.5 mm of the truth");
    auto* text = w.findChild<QTextBrowser*>("resultText");
    QVERIFY(text->toPlainText().contains("gripper_from_camera"));
    QVERIFY(text->toPlainText().contains("quaternion"));
    QVERIFY(w.document()->isModified());  // a solve is an undoable edit
    w.selectSample(3);
    screenshot(&w, "main-sample-session");
    if (auto* plots = w.findChild<QWidget*>("dock_plots")) plots->hide();
    screenshot(&w, "main-sample-session-no-plots");
    screenshot(w.sceneView(), "scene-view-only");
  }

  void flagsCorruptedSamplesAndLinksSelection() {
    QTemporaryDir dir;
    gui::MainWindow w;
    w.resize(1600, 1000);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.openPath(writeSyntheticSession(dir, 15)));
    QSignalSpy finished(&w, &gui::MainWindow::solveFinished);
    w.solve();
    QVERIFY(finished.wait(30000));
    QVERIFY(finished.at(0).at(0).toBool());
    const auto& snap = w.snapshot();
    QCOMPARE(snap.samples[4].state == widgets::SampleState::Good, false);
    QCOMPARE(snap.samples[11].state == widgets::SampleState::Good, false);
    QCOMPARE(snap.samples[0].state, widgets::SampleState::Good);
    QVERIFY(!snap.samples[4].reason.empty());
    // Linked selection: the list drives the 3D view and the image; the 3D view drives the list.
    auto* table = w.findChild<QTableView*>("sampleTable");
    table->setCurrentIndex(table->model()->index(4, 1));
    QCOMPARE(w.selectedSample(), 4);
    QCOMPARE(w.sceneView()->selectedSample(), 4);
    emit w.sceneView()->samplePicked(11);
    QCOMPARE(table->currentIndex().row(), 11);
    QCOMPARE(w.selectedSample(), 11);
    screenshot(&w, "main-corrupted-selected");
  }

  void opensACoreSessionWithImagesInAWorker() {
    // projects/synthetic-eye-in-hand: session.json with 10 pending images and the truth.
    QTemporaryDir dir;
    const QString src = QStringLiteral(HEW_SOURCE_DIR "/projects/synthetic-eye-in-hand");
    QVERIFY(copyProject(src, dir));
    gui::MainWindow w;
    w.resize(1600, 1000);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QSignalSpy opened(&w, &gui::MainWindow::sessionOpened);
    QVERIFY(w.openPath(dir.path()));
    // Detection runs in a worker: the call returned before the samples arrived.
    QCOMPARE(opened.count(), 0);  // detection runs in the worker: nothing yet
    QVERIFY(opened.wait(60000));
    QCOMPARE(opened.at(0).at(0).toBool(), true);
    const auto& samples = w.document()->samples();
    QCOMPARE(samples.size(), size_t(10));
    size_t withCorners = 0;
    for (const auto& s : samples) {
      withCorners += s.detection && s.detection->found && s.state == session::SampleState::Detected;
      QVERIFY(QFileInfo::exists(dir.filePath(QString::fromStdString(s.image))));
    }
    QVERIFY2(withCorners >= 8, "the chessboard is found in most synthetic images");
    QVERIFY(w.document()->session().camera.has_value());
    QVERIFY(std::abs(w.document()->session().camera->intrinsics.fx - 465.0) <
            1.0);  // the session's intrinsics
    QSignalSpy finished(&w, &gui::MainWindow::solveFinished);
    w.solve();
    QVERIFY(finished.wait(30000));
    QVERIFY(finished.at(0).at(0).toBool());
    const auto& r = *w.document()->report();
    const auto& x = r.results[static_cast<size_t>(r.selected)].handEye;  // gripper_from_camera
    QFile truthFile(src + "/ground_truth.json");
    QVERIFY(truthFile.open(QIODevice::ReadOnly));
    const QJsonArray t =
        QJsonDocument::fromJson(truthFile.readAll()).object()["gripper_from_camera"].toArray();
    QCOMPARE(t.size(), 16);
    const Eigen::Vector3d trueT(t[3].toDouble(), t[7].toDouble(), t[11].toDouble());
    QVERIFY2((x.translation() - trueT).norm() < 0.003, "X within 3 mm of the hidden truth");
    w.selectSample(2);
    screenshot(&w, "core-session-solved");
    // Exclude a sample and save: the core session is written back (atomically) and reloads.
    w.document()->undoStack()->push(
        new gui::SetExcludedCommand(w.document(), {1}, true, "blurred"));
    const Status saved = w.document()->save(dir.filePath("session.json"));
    QVERIFY2(saved.isOk(), saved.message().c_str());
    gui::MainWindow again;
    QSignalSpy reopened(&again, &gui::MainWindow::sessionOpened);
    QVERIFY(again.openPath(dir.filePath("session.json")));
    QVERIFY(reopened.count() == 1 || reopened.wait(30000));
    QCOMPARE(again.document()->samples().size(), size_t(10));
    QCOMPARE(again.document()->samples()[1].state, session::SampleState::Excluded);
    QCOMPARE(again.document()->samples()[1].reason, std::string("blurred"));
    QVERIFY(again.document()->samples()[0].detection.has_value());  // detections were saved
    QVERIFY(again.document()->report() ==
            nullptr);  // the exclusion cleared the result before saving
  }

  void sameSessionSameAnswerInGuiCliAndReport() {
    // One session, one pipeline: the GUI's solve, `calibrate --json` and `report` give the
    // same selected transform, refinement, flagged samples and verdict; the saved result
    // reloads without solving.
    QTemporaryDir dir;
    const QString src = QStringLiteral(HEW_SOURCE_DIR "/projects/synthetic-eye-in-hand");
    QVERIFY(copyProject(src, dir));
    const QString file = dir.filePath("session.json");
    gui::MainWindow w;
    w.show();
    QSignalSpy opened(&w, &gui::MainWindow::sessionOpened);
    QVERIFY(w.openPath(file));
    QVERIFY(opened.wait(60000));
    QVERIFY(w.saveTo(file));  // the prepared session (detections, poses), no result yet
    QSignalSpy finished(&w, &gui::MainWindow::solveFinished);
    w.solve();
    QVERIFY(finished.wait(60000));
    const session::CalibrationResult gui = *w.document()->result();
    QVERIFY(gui.report && gui.report->selected >= 0);

    QVERIFY(testdata::sameAnswerFromTheCommandLine(file, dir, gui));
    const handeye::FrameNames names = handeye::frameNames(handeye::Setup::EyeInHand);
    const auto& best = gui.report->results[static_cast<size_t>(gui.report->selected)];
    // Saved with its result, the session reopens showing it (no solve ran: the job is idle).
    QVERIFY(w.saveTo(file));
    gui::MainWindow again;
    QVERIFY(again.openPath(file));
    QVERIFY(again.document()->report() != nullptr);
    QCOMPARE(again.jobRunner()->state(), gui::JobState::Idle);
    const auto& reloaded =
        again.document()->report()->results[static_cast<size_t>(gui.report->selected)];
    QVERIFY((reloaded.handEye.matrix() - best.handEye.matrix()).cwiseAbs().maxCoeff() < 1e-12);
    QVERIFY(again.findChild<QTextBrowser*>("resultText")->toPlainText().contains(names.handEye));
  }

  void vispSessionSolvedInTheWorkbenchAsOnTheCommandLine() {
    // The real ViSP Franka eye-in-hand set (../shared/datasets), imported by the command line:
    // the GUI's solve gives what `calibrate` and `report` give, and the window shows it.
    QTemporaryDir dir;
    const QString file = dir.filePath("visp.json");
    if (!testdata::vispDatasetPresent())
      QSKIP("../shared/datasets/visp-franka-eye-in-hand is not here");
    QCOMPARE(testdata::importVispSession(file), 0);
    gui::MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QSignalSpy opened(&w, &gui::MainWindow::sessionOpened);
    QVERIFY(w.openPath(file));
    QVERIFY(opened.count() == 1 || opened.wait(120000));
    QSignalSpy finished(&w, &gui::MainWindow::solveFinished);
    w.solve();
    QVERIFY(finished.wait(120000));
    const session::CalibrationResult gui = *w.document()->result();
    QVERIFY(gui.report && gui.report->selected >= 0);
    QVERIFY(gui.assessment.verdict.passed);
    QVERIFY(testdata::sameAnswerFromTheCommandLine(file, dir, gui));
    screenshot(&w, "visp-solved");
  }

  void stackedPlotsGoSideBySideInALowWideDock() {
    // The plots dock along the bottom of a 1366×768 screen is a strip about 1300×190 px: the
    // residual and invariant plots' two stacked charts are then laid side by side, so that
    // each keeps a readable height; a taller view stacks them again.
    widgets::PlotView view(widgets::PlotKind::SampleResiduals);
    view.resize(1300, 190);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    QVERIFY(view.wideLayout());
    view.resize(700, 500);
    QVERIFY(!view.wideLayout());
    view.resize(1300, 190);
    QVERIFY(view.wideLayout());
  }

  void resetLayoutGivesThePlotsTheirHeightBack() {
    // A technician drags the plots dock down to its minimum; View > Reset Layout brings back
    // the layout that fits the window (the plots about a third of its height).
    gui::MainWindow w;
    w.resize(1366, 740);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    auto* plots = w.findChild<QDockWidget*>("dock_plots");
    QVERIFY(plots);  // (its first height comes from the test machine's saved layout)
    w.resizeDocks({plots}, {40}, Qt::Vertical);  // as low as its minimum allows
    QTRY_VERIFY(plots->height() < 185);
    QAction* reset = nullptr;
    for (QAction* a : w.findChildren<QAction*>())
      if (a->text() == "Reset &Layout") reset = a;
    QVERIFY(reset);
    reset->trigger();
    QTRY_VERIFY(plots->height() >= 185);  // fitDocksToWindow: max(190, a quarter of 740)
    // The 3D view is the largest single view (the plots dock holds two charts side by side).
    const QSize scene = w.sceneView()->size();
    QVERIFY2(scene.width() * scene.height() > plots->width() * plots->height() / 2,
             qPrintable(QString("3D view %1×%2, plots %3×%4")
                            .arg(scene.width())
                            .arg(scene.height())
                            .arg(plots->width())
                            .arg(plots->height())));
  }

  void liveAcquisitionInTheSimulatedCell() {
    // Connect the simulated cell, see the target, take samples at the guided suggestions
    // (sending the virtual arm there), and solve: X near the cell's hidden truth.
    QTemporaryDir dir;
    gui::MainWindow w;
    w.resize(1600, 1000);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QString why;
    QVERIFY2(testdata::connectSimulatedCell(w, dir.filePath("live"), &why), qPrintable(why));
    screenshot(&w, "live-simulated-cell");
    QObject::connect(w.livePanel(), &gui::LivePanel::statusMessage,
                     [](const QString& t, bool error) {
                       if (error) qWarning("live: %s", qPrintable(t));
                     });
    // The suggestions (core/jobs' GuidedAcquisition, the same policy as `acquire`) assume a
    // nominal mount for the first views, then a quick estimate; a refused pose backs off down
    // the policy's ladder.
    const size_t wanted = 8;
    const testdata::LiveCollect c = testdata::collectInSimulatedCell(w, wanted);
    QVERIFY2(c.failure.isEmpty(), qPrintable(c.failure));
    const size_t usable = c.usable, taken = c.taken, moved = c.moved;
    QCOMPARE(usable, wanted);
    QVERIFY2(moved + 2 >= wanted,
             "the arm reached (at least part of the way to) nearly every suggestion");
    const size_t count = taken;
    QVERIFY(QFileInfo::exists(dir.filePath("live/session.json")));
    QCOMPARE(w.document()->session().samples.size(), size_t(count));
    QSignalSpy finished(&w, &gui::MainWindow::solveFinished);
    w.solve();
    QVERIFY(finished.wait(30000));
    QVERIFY2(
        finished.at(0).at(0).toBool(),
        qPrintable(w.findChild<QLabel*>("statusText") ? w.findChild<QLabel*>("statusText")->text()
                                                      : QString()));
    const auto& r = *w.document()->report();
    const auto& x = r.results[static_cast<size_t>(r.selected)].handEye;  // gripper_from_camera
    const auto truth = acquisition::defaultSimulatedCell(handeye::Setup::EyeInHand).handEye;
    const double rotDeg = geometry::angleBetween(x.rotation(), truth.rotation()) * 180.0 / M_PI;
    const double transMm = (x.translation() - truth.translation()).norm() * 1000.0;
    qInfo("live simulated cell, %zu samples taken, %zu usable: X error %.3f deg / %.2f mm", taken,
          usable, rotDeg, transMm);
    // 8 views, the policy's moves (up to 90° once X is estimated), corners σ 0.3 px (measured:
    // 0.05° / 0.3 mm). The headless `acquire --auto-poses` (15 views) is the 0.1° / 1 mm test;
    // this one checks
    // the chain GUI → recorder → detection → solve (a frame paired with the wrong pose costs
    // degrees).
    QVERIFY2(rotDeg < 0.5 && transMm < 5.0, "X within 0.5 deg / 5 mm of the hidden truth");
    screenshot(&w, "live-solved");
  }

  void guidedModeSuggestsAPoseAndListsRetakes() {
    // The guided panel (a tab behind Samples) computes when shown: the next pose with its
    // robot target once solved, and the samples to re-take with core/'s reason.
    QTemporaryDir dir;
    gui::MainWindow w;
    w.resize(1600, 1000);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.openPath(writeSyntheticSession(dir, 15)));
    QSignalSpy finished(&w, &gui::MainWindow::solveFinished);
    w.solve();
    QVERIFY(finished.wait(30000));
    auto* panel = w.findChild<gui::GuidedPanel*>("guidedPanel");
    QVERIFY(panel);
    w.findChild<QDockWidget*>("dock_guided")->raise();
    QTRY_VERIFY(panel->isVisible());
    // The advisor runs in a worker: an answer computed before the solve (when the dock was
    // already on screen) may be shown first; the solved one follows.
    QTRY_VERIFY_WITH_TIMEOUT(panel->suggestionText().contains("base_from_gripper") ||
                                 panel->suggestionText().contains("No move"),
                             20000);
    QVERIFY2(panel->suggestionText().contains("Next pose") ||
                 panel->suggestionText().contains("No move"),
             qPrintable(panel->suggestionText()));
    QVERIFY2(panel->suggestionText().contains("base_from_gripper") ||
                 panel->suggestionText().contains("No move"),
             qPrintable("once solved, the suggestion names the robot pose to go to: " +
                        panel->suggestionText()));
    auto* retake = w.findChild<QListWidget*>("retakeList");
    QVERIFY(retake);
    QCOMPARE(retake->count(), 2);  // the two corrupted samples, s05 and s12
    QVERIFY(retake->item(0)->text().startsWith("s05: "));
    QVERIFY(retake->item(1)->text().startsWith("s12: "));
    QTRY_VERIFY_WITH_TIMEOUT(w.sceneView()->frameCount() > 0, 20000);
    screenshot(&w, "guided-mode");
  }

  void undoRedoOfExcludeAndSettings() {
    gui::MainWindow w;
    w.show();
    QVERIFY(w.openPath(kSample));
    QSignalSpy finished(&w, &gui::MainWindow::solveFinished);
    w.solve();
    QVERIFY(finished.wait(30000));
    auto* doc = w.document();
    QVERIFY(doc->report() != nullptr);
    auto* table = w.findChild<QTableView*>("sampleTable");
    // Untick "use" of sample 2 through the model, like a click on the checkbox.
    QVERIFY(
        table->model()->setData(table->model()->index(2, 0), Qt::Unchecked, Qt::CheckStateRole));
    QCOMPARE(doc->samples()[2].state, session::SampleState::Excluded);
    QVERIFY(doc->report() == nullptr);  // the result no longer matches the data
    doc->undoStack()->undo();
    QCOMPARE(doc->samples()[2].state, session::SampleState::Detected);
    QVERIFY(doc->report() != nullptr);  // the result comes back with the data
    doc->undoStack()->redo();
    QCOMPARE(doc->samples()[2].state, session::SampleState::Excluded);
    QTRY_COMPARE(table->model()->data(table->model()->index(2, 0), Qt::CheckStateRole).toInt(),
                 int(Qt::Unchecked));
    doc->undoStack()->undo();
    // Settings: a threshold change is undoable and keeps the result.
    auto s = doc->settings();
    s.calibration.maxRotationResidualDeg = 0.01;
    doc->undoStack()->push(new gui::SetSettingsCommand(doc, s, "Change thresholds"));
    QCOMPARE(doc->settings().calibration.maxRotationResidualDeg, 0.01);
    QVERIFY(doc->report() != nullptr);
    // The verdict follows the thresholds (decided by core again): every sample is beyond 0.01°.
    QVERIFY(!doc->result()->assessment.verdict.passed);
    doc->undoStack()->undo();
    QCOMPARE(doc->settings().calibration.maxRotationResidualDeg, 0.0);  // no tolerance: statistical
    // Undo past the solve: no result.
    doc->undoStack()->undo();
    QVERIFY(doc->report() == nullptr);
    QVERIFY(!doc->isModified());
  }

  void savesAtomicallyAndReloads() {
    QTemporaryDir dir;
    const QString path = dir.filePath("session.json");
    {
      gui::MainWindow w;
      w.show();
      QVERIFY(w.openPath(kSample));
      auto* doc = w.document();
      doc->undoStack()->push(new gui::SetExcludedCommand(doc, {1, 5}, true, "blurred image"));
      auto s = doc->settings();
      s.calibration.maxTranslationResidualMm = 3.5;
      doc->undoStack()->push(new gui::SetSettingsCommand(doc, s, "Change thresholds"));
      QVERIFY(doc->isModified());
      QVERIFY(w.saveTo(path));
      QVERIFY(!doc->isModified());
      QVERIFY(!w.windowTitle().isEmpty());
    }
    QVERIFY(QFile::exists(path));
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files).size(), 1);  // no temporary left behind
    gui::MainWindow w2;
    w2.show();
    QVERIFY(w2.openPath(path));
    const auto& samples = w2.document()->samples();
    QCOMPARE(samples.size(), size_t(12));
    QVERIFY(samples[1].state == session::SampleState::Excluded &&
            samples[5].state == session::SampleState::Excluded &&
            samples[0].state != session::SampleState::Excluded);
    QCOMPARE(QString::fromStdString(samples[1].reason), QString("blurred image"));
    QCOMPARE(w2.document()->settings().calibration.maxTranslationResidualMm, 3.5);
    QVERIFY(!w2.document()->isModified());
    // Autosave and recovery: an unsaved edit survives through the autosave file.
    w2.document()->undoStack()->push(
        new gui::SetExcludedCommand(w2.document(), {7}, true, "late edit"));
    QVERIFY(w2.writeAutosave());
    gui::MainWindow w3;
    QVERIFY(w3.openPath(path));
    QVERIFY(w3.document()->samples()[7].state != session::SampleState::Excluded);
    QVERIFY(w3.recoverAutosave());
    QCOMPARE(w3.document()->samples()[7].state, session::SampleState::Excluded);
    QFile::remove(w3.autosavePath());
  }

  void rejectsACorruptDocumentAndKeepsTheSession() {
    QTemporaryDir dir;
    const QString bad = dir.filePath("bad.json");
    QFile f(bad);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(
        "{\"format\": \"handeye-workbench-session\", \"schema_version\": 2, \"samples\": [{\"id\": "
        "\"a\", "
        "\"base_from_gripper\": [1,2,3]}]}");
    f.close();
    gui::MainWindow w;
    QVERIFY(w.openPath(kSample));
    QVERIFY(!w.openPath(bad));
    QCOMPARE(w.document()->samples().size(), size_t(12));  // the open session is untouched
    QVERIFY(w.lastMessage().contains("base_from_gripper"));
  }

  // D1/D2 of the reliability review: wrong-typed fields and deep nesting are an error message
  // (a dialog when dialogs are on), never an abort of the window.
  void refusesWrongTypedAndDeepSessionsWithAMessage() {
    QTemporaryDir dir;
    const std::pair<const char*, std::string> cases[] = {
        {"format must be the text", R"({"format": 5, "schema_version": 1, "samples": []})"},
        {"max_rotation_residual_deg must be a number",
         R"({"format": "handeye-workbench-session", "schema_version": 1, "samples": [],)"
         R"( "notes": {"workbench": {"max_rotation_residual_deg": "x"}}})"},
        {"nested deeper than 64", R"({"format": "handeye-workbench-session", "notes": )" +
                                      std::string(200000, '[') + std::string(200000, ']') + "}"}};
    gui::MainWindow w;
    QVERIFY(w.openPath(kSample));
    int k = 0;
    for (const auto& [message, text] : cases) {
      const QString path = dir.filePath(QString("bad%1.json").arg(k++));
      QFile f(path);
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write(text.data(), static_cast<qint64>(text.size()));
      f.close();
      QVERIFY(!w.openPath(path));
      QVERIFY2(w.lastMessage().contains(message), qPrintable(w.lastMessage()));
      QCOMPARE(w.document()->samples().size(), size_t(12));
    }
  }

  void cancelsARunningSolveAndLeavesTheSessionAsItWas() {
    QTemporaryDir dir;
    gui::MainWindow w;
    w.show();
    QVERIFY(w.openPath(writeSyntheticSession(dir, 400, {})));
    auto s = w.document()->settings();
    s.calibration.motions = handeye::MotionSet::AllPairs;  // 79 800 motions: long enough to cancel
    w.document()->undoStack()->push(
        new gui::SetSettingsCommand(w.document(), s, "Change motion set"));
    const int undoCount = w.document()->undoStack()->count();
    QSignalSpy finished(&w, &gui::MainWindow::solveFinished);
    w.solve();
    QVERIFY(w.jobRunner()->isBusy());
    QTest::qWait(20);
    QElapsedTimer cancelTimer;
    cancelTimer.start();
    w.cancelSolve();
    QVERIFY(finished.wait(120000));
    qInfo("cancel to finished: %lld ms", static_cast<long long>(cancelTimer.elapsed()));
    QCOMPARE(finished.at(0).at(0).toBool(), false);
    QVERIFY(w.document()->report() == nullptr);
    QCOMPARE(w.document()->undoStack()->count(), undoCount);
    QVERIFY(w.lastMessage().contains("cancelled"));
  }

  void reportsDegenerateDataWithTheCoreMessage() {
    // Every motion about the same axis: the rotation of X is not determined (thesis 2.5).
    QTemporaryDir dir;
    std::vector<handeye::PoseSample> samples;
    const auto x = testdata::trueGripperFromCamera();
    const auto baseFromTarget = testdata::trueBaseFromTarget();
    for (int i = 0; i < 6; ++i) {
      handeye::PoseSample s;
      s.id = "p" + std::to_string(i);
      s.baseFromGripper =
          geometry::Rigid3(geometry::rotationFromAxisAngle(Eigen::Vector3d::UnitZ(), 0.3 * i),
                           Eigen::Vector3d(0.5, 0.1 * i, 0.4));
      s.cameraFromTarget = (s.baseFromGripper * x).inverse() * baseFromTarget;
      samples.push_back(s);
    }
    testdata::writePoseCsv(samples, dir.filePath("robot_poses.csv").toStdString(),
                           dir.filePath("camera_poses.csv").toStdString());
    gui::MainWindow w;
    QVERIFY(w.openPath(dir.path()));
    QSignalSpy finished(&w, &gui::MainWindow::solveFinished);
    w.solve();
    QVERIFY(finished.wait(30000));
    QCOMPARE(finished.at(0).at(0).toBool(), false);
    QVERIFY(w.document()->report() == nullptr);
    QVERIFY2(w.lastMessage().contains("axis") || w.lastMessage().contains("axes"),
             qPrintable(w.lastMessage()));
  }
};

QTEST_MAIN(MainWindowTest)
#include "MainWindowTest.moc"
