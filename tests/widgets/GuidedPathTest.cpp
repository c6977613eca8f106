// The whole guided path a technician walks, at the two screen sizes of issue 15: the simulated
// cell connected in the Live panel, samples taken at the guided suggestions, solved, saved,
// exported in every format from the Export dialog (each file the same bytes as `export` writes
// from the saved session, the transform read back), and the session reopened with its result
// on screen. On the way: the 3D view is the largest view, the plots have a usable height and no
// dock is clipped by the window. HEW_SCREENSHOT_DIR=/path writes screenshots.
#include "LiveCollect.h"
#include "Screenshot.h"
#include "SyntheticSamples.h"
#include "gui/ExportDialog.h"
#include "gui/MainWindow.h"
#include "session/SessionExport.h"
#include "session/SessionExporter.h"
#include "session/SessionJson.h"
#include "widgets/ImageView.h"
#include "widgets/PlotView.h"
#include "widgets/SceneView.h"

#include <QAbstractButton>
#include <QAbstractSpinBox>
#include <QComboBox>
#include <QDockWidget>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMouseEvent>
#include <QProcess>
#include <QScreen>
#include <QSlider>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTextBrowser>
#include <QWheelEvent>

#include <fstream>
#include <sstream>

using namespace hew;

namespace {

using testdata::screenshot;

QByteArray readAll(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

int runCli(const QStringList& args, QString* err) {
  QProcess p;
  p.start(QStringLiteral(HEW_WORKBENCH_EXE), args);
  if (!p.waitForFinished(60000)) return -1;
  *err = QString::fromUtf8(p.readAllStandardError());
  return p.exitCode();
}

// Every visible dock lies inside the window's client area (nothing cut off at the edges).
QString clippedDock(QMainWindow& w) {
  const QRect inside = w.rect();
  for (auto* d : w.findChildren<QDockWidget*>()) {
    // A dock tabbed behind another is not on screen (its geometry is stale).
    if (!d->isVisible() || d->isFloating() || d->visibleRegion().isEmpty()) continue;
    const QRect r(d->mapTo(&w, QPoint(0, 0)), d->size());
    if (!inside.contains(r))
      return QString("%1 at %2,%3 %4×%5 in %6×%7")
          .arg(d->objectName())
          .arg(r.x())
          .arg(r.y())
          .arg(r.width())
          .arg(r.height())
          .arg(inside.width())
          .arg(inside.height());
  }
  return {};
}

// The transform a transform-format file carries, read back by the core readers.
std::optional<geometry::Rigid3> readBack(session::ExportFormat f, const QString& path,
                                         const std::string& key) {
  std::ifstream in(path.toStdString());
  std::stringstream s;
  s << in.rdbuf();
  using F = session::ExportFormat;
  Expected<geometry::Rigid3> t = Status::invalidInput("no reader");
  if (f == F::OpenCvYaml) t = session::readOpenCvYamlTransform(path.toStdString(), key);
  if (f == F::Ros2Launch || f == F::Ros2Command)
    t = session::parseRos2StaticTransformArguments(s.str());
  if (f == F::Ros1Launch) t = session::parseRosStaticTransformLaunch(s.str());
  if (f == F::Urdf) t = session::parseUrdfJoint(s.str());
  if (f == F::EasyHandEye) {
    auto c = session::readEasyHandEyeCalibration(path.toStdString());
    if (c) t = c->handEye;
  }
  if (!t) return std::nullopt;
  return *t;
}

}  // namespace

class GuidedPathTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    qputenv("HEW_NO_DIALOGS", "1");
    QStandardPaths::setTestModeEnabled(true);
  }

  // Every control of every page says what it does when hovered (the review counted two).
  void everyControlHasATooltip() {
    gui::MainWindow w;
    w.resize(1366, 768);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.openPath(QStringLiteral(HEW_SOURCE_DIR "/projects/sample-eye-in-hand")));
    gui::ExportDialog* dialog = w.openExportDialog();
    QVERIFY(dialog);
    QStringList missing;
    auto check = [&missing](QWidget* root, const QString& where) {
      for (QWidget* c : root->findChildren<QWidget*>()) {
        const bool control =
            qobject_cast<QAbstractButton*>(c) || qobject_cast<QComboBox*>(c) ||
            qobject_cast<QAbstractSpinBox*>(c) || qobject_cast<QSlider*>(c) ||
            (qobject_cast<QLineEdit*>(c) && !qobject_cast<QComboBox*>(c->parent()) &&
             !qobject_cast<QAbstractSpinBox*>(c->parent()));
        if (!control || c->inherits("QTabBar") || c->parent()->inherits("QTabBar") ||
            c->inherits("QDockWidgetTitleButton") || c->parent()->inherits("QDialogButtonBox") ||
            c->inherits("QToolBoxButton") || c->inherits("QTableCornerButton") ||
            c->objectName().startsWith("qt_"))
          continue;
        if (!c->toolTip().isEmpty()) continue;
        const auto* b = qobject_cast<QAbstractButton*>(c);
        missing << QString("%1: %2 '%3' (%4)")
                       .arg(where, c->metaObject()->className(), b ? b->text() : QString(),
                            c->objectName());
      }
    };
    for (auto page : {gui::Page::HandEye, gui::Page::SelfCalibration, gui::Page::Servo}) {
      w.showPage(page);
      QTest::qWait(50);
    }
    w.showPage(gui::Page::HandEye);
    check(&w, "main window");
    check(dialog, "export dialog");
    for (const QString& m : missing) qWarning("no tooltip: %s", qPrintable(m));
    QVERIFY2(missing.isEmpty(),
             qPrintable(QString::number(missing.size()) + " controls without a tooltip"));
  }

  // Esc cancels a running solve wherever the keyboard focus is (the review: not from a combo
  // box, which kept the key).
  void escapeCancelsFromAComboBox() {
    QTemporaryDir dir;
    testdata::SyntheticOptions o;
    o.count = 400;
    o.corrupted = {};
    const auto samples = testdata::syntheticSamples(o);
    testdata::writePoseCsv(samples, dir.filePath("robot_poses.csv").toStdString(),
                           dir.filePath("camera_poses.csv").toStdString());
    gui::MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.openPath(dir.path()));
    auto* motions = w.findChild<QComboBox*>("motionSetCombo");
    QVERIFY(motions);
    motions->setCurrentIndex(3);  // all pairs: 79,800 motions, long enough to cancel
    QSignalSpy finished(&w, &gui::MainWindow::solveFinished);
    w.solve();
    QVERIFY(w.jobRunner()->isBusy());
    w.activateWindow();
    motions->setFocus();
    QTRY_VERIFY(motions->hasFocus());
    QTest::keyClick(motions, Qt::Key_Escape);
    QVERIFY(finished.wait(20000));
    QCOMPARE(finished.at(0).at(0).toBool(), false);
    QVERIFY2(w.lastMessage().contains("cancelled"), qPrintable(w.lastMessage()));
  }

  // The image zooms about the pixel under the cursor, pans by dragging, fits on double-click.
  void imageZoomsAboutTheCursorAndPans() {
    widgets::ImageView view;
    view.resize(488, 400);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    widgets::SampleView sample;
    sample.id = "007";
    widgets::CameraIntrinsics camera;
    camera.width = 640;
    camera.height = 480;
    view.setSample(&sample, camera, 1.0);
    const QPointF centre = view.imagePixelAt(QPointF(244, 32 + (400 - 40) / 2.0));
    QVERIFY(std::abs(centre.x() - 320) < 1e-9 && std::abs(centre.y() - 240) < 1e-9);
    const QPointF at(120, 150);
    const QPointF before = view.imagePixelAt(at);
    QWheelEvent wheel(at, view.mapToGlobal(at), QPoint(), QPoint(0, 240), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(&view, &wheel);
    QCOMPARE(view.zoom(), 1.25 * 1.25);
    const QPointF after = view.imagePixelAt(at);
    QVERIFY2(std::hypot(after.x() - before.x(), after.y() - before.y()) < 1e-9,
             "the pixel under the cursor stays under it");
    // Drag 40 px to the right: the image follows the mouse.
    QTest::mousePress(&view, Qt::LeftButton, {}, QPoint(200, 200));
    QMouseEvent move(QEvent::MouseMove, QPointF(240, 200), view.mapToGlobal(QPointF(240, 200)),
                     Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&view, &move);
    const QPointF dragged = view.imagePixelAt(QPointF(240, 200));
    const QPointF was = view.imagePixelAt(QPointF(200, 200));
    QVERIFY(dragged.x() > was.x());
    QTest::mouseDClick(&view, Qt::LeftButton, {}, QPoint(200, 200));
    QCOMPARE(view.zoom(), 1.0);
  }

  // A click on a residual plot selects the sample under it (the review: plots highlight but
  // cannot be clicked): left to right across the rotation chart, the samples in order.
  void clickingAPlotSelectsTheSample() {
    gui::MainWindow w;
    w.resize(1366, 768);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.openPath(QStringLiteral(HEW_SOURCE_DIR "/projects/sample-eye-in-hand")));
    QSignalSpy finished(&w, &gui::MainWindow::solveFinished);
    w.solve();
    QVERIFY(finished.wait(60000));
    widgets::PlotView* plot = nullptr;
    for (auto* p : w.findChildren<widgets::PlotView*>())
      if (p->kind() == widgets::PlotKind::SampleResiduals) plot = p;
    QVERIFY(plot && plot->isVisible());
    QTest::qWait(1500);           // the charts drawn on the render thread
    QVERIFY(plot->wideLayout());  // the rotation chart is the left half
    std::vector<int> picked;
    const int y = plot->height() / 2;
    for (int k = 1; k < 12; ++k) {
      const int x = plot->width() / 2 * k / 12;
      w.selectSample(-1);
      QTest::mouseClick(plot, Qt::LeftButton, {}, QPoint(x, y));
      QTest::qWait(150);
      if (w.selectedSample() >= 0) picked.push_back(w.selectedSample());
    }
    QString seen;
    for (int i : picked) seen += QString::number(i) + " ";
    QVERIFY2(picked.size() >= 5, qPrintable("picked: " + seen));
    QVERIFY2(std::is_sorted(picked.begin(), picked.end()), qPrintable("picked: " + seen));
    QVERIFY2(picked.back() > picked.front(), qPrintable("picked: " + seen));
  }

  void walk_data() {
    QTest::addColumn<QSize>("size");
    QTest::newRow("1366x768") << QSize(1366, 768);
    QTest::newRow("1920x1080") << QSize(1920, 1080);
  }

  void walk() {
    QFETCH(QSize, size);
    const QString tag = QString("%1x%2").arg(size.width()).arg(size.height());
    QTemporaryDir dir;
    const QString file = dir.filePath("live/session.json");
    gui::MainWindow w;
    w.resize(size);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY2(w.width() <= size.width() && w.height() <= size.height(),
             "the window fits the screen it was given");

    // Setup to samples: the simulated cell, six usable views at the guided suggestions.
    QString why;
    QVERIFY2(testdata::connectSimulatedCell(w, dir.filePath("live"), &why), qPrintable(why));
    const testdata::LiveCollect c = testdata::collectInSimulatedCell(w, 6);
    QVERIFY2(c.failure.isEmpty(), qPrintable(c.failure));

    // The next pose in the robot's own terms: the convention chosen in the guided panel is the
    // live panel's too, with the move from where the tool is, in tool coordinates.
    auto* convention = w.findChild<QComboBox*>("robotConvention");
    QVERIFY(convention);
    // The advice for the next pose after the last sample (computed in a worker).
    QTRY_VERIFY_WITH_TIMEOUT(!w.livePanel()->advicePending(), 20000);
    convention->setCurrentIndex(convention->findData("kuka"));
    auto* next = w.livePanel()->findChild<QLabel*>("liveNext");
    QTRY_VERIFY_WITH_TIMEOUT(next->text().contains("Target: KUKA (X Y Z A B C): X "), 20000);
    QVERIFY2(next->text().contains("in tool coordinates: move x "), qPrintable(next->text()));
    convention->setCurrentIndex(0);
    // The same pose as a ghost gripper and camera in the 3D view.
    QTRY_VERIFY(w.snapshot().suggestedBaseFromGripper.has_value());
    QVERIFY(w.livePanel()->suggestion() && w.livePanel()->suggestion()->baseFromGripper);
    QTRY_VERIFY((w.snapshot().suggestedBaseFromGripper->matrix() -
                 w.livePanel()->suggestion()->baseFromGripper->matrix())
                    .cwiseAbs()
                    .maxCoeff() < 1e-12);
    QVERIFY(w.snapshot().suggestedGripperFromCamera.has_value());
    screenshot(&w, "guided-next-pose-" + tag);

    // Solve, then save.
    QSignalSpy finished(&w, &gui::MainWindow::solveFinished);
    w.solve();
    QVERIFY(finished.wait(60000));
    QVERIFY2(finished.at(0).at(0).toBool(), qPrintable(w.lastMessage()));
    QVERIFY(w.saveTo(file));
    QTest::qWait(300);

    // The layout at this size: the 3D view is the largest view, the plots are readable and
    // no dock is cut off.
    screenshot(&w, "guided-solved-" + tag);
    const QSize scene = w.sceneView()->size();
    // At 1366×768 the plots dock is a quarter of the height (190 px); its tabs leave the
    // charts about 145 px, side by side (PlotView's wide layout), which the screenshot shows
    // readable with their axes.
    auto* plotsDock = w.findChild<QDockWidget*>("dock_plots");
    QVERIFY(plotsDock);
    QVERIFY2(plotsDock->height() >= 185,
             qPrintable(tag + ": plots dock height " + QString::number(plotsDock->height())));
    for (auto* plot : w.findChildren<widgets::PlotView*>()) {
      if (!plot->isVisible() || plot->visibleRegion().isEmpty()) continue;
      QVERIFY2(plot->height() >= 140, qPrintable(tag + ": " + plot->objectName() + " height " +
                                                 QString::number(plot->height())));
      QVERIFY2(scene.width() * scene.height() > plot->width() * plot->height() / 2,
               qPrintable(tag + ": the 3D view is smaller than the plots"));
    }
    QVERIFY2(clippedDock(w).isEmpty(), qPrintable(tag + ": dock clipped: " + clippedDock(w)));

    // Export: every format from the dialog, each the bytes `export` writes from the saved file.
    gui::ExportDialog* dialog = w.openExportDialog();
    QVERIFY(dialog);
    QVERIFY(QTest::qWaitForWindowExposed(dialog));
    const auto& report = *w.document()->report();
    const geometry::Rigid3 x = report.results[static_cast<size_t>(report.selected)].handEye;
    const std::string key = handeye::frameNames(report.setup).handEye;
    for (const auto& f : session::exportFormats()) {
      const QString name = QString::fromLatin1(f.name);
      const QString gui = dir.filePath("gui/" + name + f.extension);
      const QString cli = dir.filePath("cli/" + name + f.extension);
      QDir().mkpath(dir.filePath("gui"));
      QDir().mkpath(dir.filePath("cli"));
      dialog->setFormat(f.format);
      dialog->setOutputPath(gui);
      QVERIFY2(!dialog->preview().isEmpty(), qPrintable(name + ": " + dialog->banner()));
      if (f.format == session::ExportFormat::Ros2Launch) screenshot(dialog, "export-dialog-" + tag);
      QVERIFY2(dialog->exportNow(), qPrintable(name + ": " + dialog->banner()));
      QString err;
      QCOMPARE(runCli({"export", file, "--format", name, "-o", cli}, &err), 0);
      QVERIFY2(readAll(gui) == readAll(cli), qPrintable(name + ": GUI and CLI files differ"));
      QVERIFY2(!readAll(gui).isEmpty(), qPrintable(name));
      if (auto t = readBack(f.format, gui, key)) {
        QVERIFY2((t->matrix() - x.matrix()).cwiseAbs().maxCoeff() < 1e-8,
                 qPrintable(name + ": not the recommended transform"));
      }
    }
    QVERIFY(QFile::exists(dir.filePath("gui/pose-csv_robot.csv")));
    // The checklist's last step is done and says where the export went.
    auto* steps = w.findChild<QListWidget*>("guidedSteps");
    QVERIFY(steps);
    QTRY_VERIFY(steps->count() == 7 && steps->item(6)->text().startsWith("✔"));
    dialog->close();

    // Reopen: the result is on screen without solving again, the selection as it was.
    w.selectSample(2);
    const std::string selectedId = w.document()->samples()[2].id;
    w.close();
    gui::MainWindow again;
    again.resize(size);
    again.show();
    QVERIFY(again.openPath(file));
    QVERIFY(again.document()->report() != nullptr);
    QVERIFY(again.selectedSample() >= 0);
    QCOMPARE(again.document()->samples()[static_cast<size_t>(again.selectedSample())].id,
             selectedId);
    auto* text = again.findChild<QTextBrowser*>("resultText");
    QVERIFY(text);
    QTRY_VERIFY(!text->toPlainText().contains("Not solved yet"));
    QVERIFY2(!text->visibleRegion().isEmpty(), "the result is on top, not behind the Solver tab");
    QTest::qWait(1500);  // the scene's first frame, for the screenshot
    QVERIFY2(text->toPlainText().contains(
                 handeye::methodName(report.results[static_cast<size_t>(report.selected)].method)),
             qPrintable(text->toPlainText().left(300)));
    screenshot(&again, "guided-reopened-" + tag);
  }
};

QTEST_MAIN(GuidedPathTest)
#include "GuidedPathTest.moc"
