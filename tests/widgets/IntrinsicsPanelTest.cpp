// Widget tests (label gui) of the intrinsics dock in a real MainWindow under Xvfb: loading an
// OpenCV YAML shows its values and ticks the guided checklist (a nominal camera does not); a
// bad file is named in the banner and leaves the session as it was; calibrating from a
// simulated session's images (one bent out of shape) runs in the worker, fills the per-image
// RMS and highlights the outlier; applying and loading are undone by Ctrl+Z; the overlays
// project with the loaded model; Cancel leaves the session as it was. HEW_SCREENSHOT_DIR=/path
// writes screenshots of the window and the dock at the Xvfb screen's size.
#include "ProjectCopy.h"
#include "camera/IntrinsicsIo.h"
#include "gui/IntrinsicsPanel.h"
#include "gui/MainWindow.h"

#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QScreen>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

using namespace hew;

namespace {
const QString kSample = QStringLiteral(HEW_SOURCE_DIR "/projects/sample-eye-in-hand");
const QString kSynthetic = QStringLiteral(HEW_SOURCE_DIR "/projects/synthetic-eye-in-hand");

using testdata::copyProject;

// Bends an image with a wave of a few pixels: its corners then fit no camera (as a smeared or
// rolling-shutter frame's would not), the outlier the panel must show.
bool bendImage(const QString& path) {
  const cv::Mat image = cv::imread(path.toStdString(), cv::IMREAD_UNCHANGED);
  if (image.empty()) return false;
  cv::Mat mapX(image.size(), CV_32F), mapY(image.size(), CV_32F);
  for (int v = 0; v < image.rows; ++v)
    for (int u = 0; u < image.cols; ++u) {
      mapX.at<float>(v, u) = static_cast<float>(u + 3.0 * std::sin(v / 9.0));
      mapY.at<float>(v, u) = static_cast<float>(v + 3.0 * std::cos(u / 11.0));
    }
  cv::Mat bent;
  cv::remap(image, bent, mapX, mapY, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  return cv::imwrite(path.toStdString(), bent);
}

gui::IntrinsicsPanel* showPanel(gui::MainWindow& w) {
  auto* dock = w.findChild<QDockWidget*>("dock_intrinsics");
  if (dock == nullptr) return nullptr;
  dock->show();
  dock->raise();
  return w.findChild<gui::IntrinsicsPanel*>("intrinsicsPanel");
}

// The guided checklist's Intrinsics line ("✔ 3. Intrinsics — …"), once the panel shows.
QString intrinsicsStep(gui::MainWindow& w) {
  auto* steps = w.findChild<QListWidget*>("guidedSteps");
  if (steps == nullptr) return {};
  for (int i = 0; i < steps->count(); ++i)
    if (steps->item(i)->text().contains("Intrinsics")) return steps->item(i)->text();
  return {};
}

void showGuided(gui::MainWindow& w) {
  if (auto* dock = w.findChild<QDockWidget*>("dock_guided")) {
    dock->show();
    dock->raise();
  }
}

QString label(gui::MainWindow& w, const char* name) {
  auto* l = w.findChild<QLabel*>(name);
  return l ? l->text() : QString();
}

camera::CameraIntrinsics opencvCamera() {
  camera::CameraIntrinsics k;
  k.width = 640;
  k.height = 480;
  k.fx = 612.25;
  k.fy = 611.75;
  k.cx = 318.5;
  k.cy = 244.25;
  k.model = camera::DistortionModel::RadialTangential;
  k.distortion = {-0.21, 0.07, 0.001, -0.0004, 0.0};
  return k;
}
}  // namespace

class IntrinsicsPanelTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    qputenv("HEW_NO_DIALOGS", "1");
    QStandardPaths::setTestModeEnabled(true);
  }

  void loadingAnOpenCvYamlShowsItAndTicksTheChecklist() {
    QTemporaryDir dir;
    const QString yaml = dir.filePath("left_intrinsics.yml");
    QVERIFY(camera::saveIntrinsicsOpenCv(yaml.toStdString(), opencvCamera()).isOk());
    gui::MainWindow w;
    fullScreen(w);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.openPath(kSample));  // pose CSVs: no intrinsics
    showGuided(w);
    // The drawings assume a nominal 600 px camera: the checklist does not count it.
    QTRY_VERIFY(!intrinsicsStep(w).isEmpty());
    QVERIFY2(!intrinsicsStep(w).startsWith("✔"), qPrintable(intrinsicsStep(w)));
    QVERIFY(!w.snapshot().cameraKnown);
    gui::IntrinsicsPanel* panel = showPanel(w);
    QVERIFY(panel);
    QVERIFY(label(w, "intrinsicsSource").contains("none"));

    QVERIFY(panel->loadFile(yaml));
    const auto& cam = w.document()->session().camera;
    QVERIFY(cam.has_value());
    QCOMPARE(cam->intrinsics.fx, 612.25);
    QVERIFY(QString::fromStdString(cam->source).startsWith("file:"));
    QVERIFY(w.document()->isModified());
    QVERIFY(label(w, "intrinsicsFocal").contains("612.25"));
    QVERIFY(label(w, "intrinsicsFocal").contains("611.75"));
    QVERIFY(label(w, "intrinsicsCentre").contains("318.50"));
    QVERIFY(label(w, "intrinsicsModel").contains("plumb-bob"));
    QVERIFY(label(w, "intrinsicsCoefficients").contains(QString("k1\u00a0-0.21")));
    QVERIFY(label(w, "intrinsicsSize").contains("640 × 480"));
    QVERIFY(label(w, "intrinsicsSource").contains("left_intrinsics.yml"));
    screenshot(&w, "intrinsics-loaded");
    showGuided(w);
    QTRY_VERIFY2(intrinsicsStep(w).startsWith("✔"), qPrintable(intrinsicsStep(w)));
    QVERIFY(intrinsicsStep(w).contains("612.2") || intrinsicsStep(w).contains("612.3"));

    // Undo: no intrinsics again, and the checklist says so.
    w.document()->undoStack()->undo();
    QVERIFY(!w.document()->session().camera.has_value());
    QVERIFY(!w.document()->isModified());
    QTRY_VERIFY2(!intrinsicsStep(w).startsWith("✔"), qPrintable(intrinsicsStep(w)));
    showPanel(w);
    QVERIFY(label(w, "intrinsicsSource").contains("none"));
  }

  void aBadFileIsNamedAndTheSessionIsUnchanged() {
    QTemporaryDir dir;
    const QString bad = dir.filePath("broken_camera.yaml");
    QFile f(bad);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("%YAML:1.0\ncamera_matrix: [this is not a matrix\n");
    f.close();
    gui::MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.openPath(kSample));
    gui::IntrinsicsPanel* panel = showPanel(w);
    QVERIFY(panel);
    const int undoCount = w.document()->undoStack()->count();
    QVERIFY(!panel->loadFile(bad));
    QVERIFY2(panel->bannerText().contains("broken_camera.yaml"), qPrintable(panel->bannerText()));
    QVERIFY(panel->bannerText().contains("OpenCV YAML/XML"));  // what to give instead
    QVERIFY(!w.document()->session().camera.has_value());
    QCOMPARE(w.document()->undoStack()->count(), undoCount);
    QVERIFY(!w.document()->isModified());
    // A file that does not exist is named too.
    QVERIFY(!panel->loadFile(dir.filePath("missing.xml")));
    QVERIFY(panel->bannerText().contains("missing.xml"));
    QVERIFY(!w.document()->session().camera.has_value());
  }

  void calibratesFromTheSessionImagesInAWorkerAndUndoRestores() {
    QTemporaryDir dir;
    QVERIFY(copyProject(kSynthetic, dir));
    QVERIFY(bendImage(dir.filePath("images/004.png")));
    gui::MainWindow w;
    fullScreen(w);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QSignalSpy opened(&w, &gui::MainWindow::sessionOpened);
    QVERIFY(w.openPath(dir.path()));
    QVERIFY(opened.wait(60000));
    QVERIFY(opened.at(0).at(0).toBool());
    const session::CameraInfo before = *w.document()->session().camera;  // the ground truth
    QCOMPARE(before.source, std::string("ground-truth"));
    const int undoCount = w.document()->undoStack()->count();

    gui::IntrinsicsPanel* panel = showPanel(w);
    QVERIFY(panel);
    auto* model = w.findChild<QComboBox*>("intrinsicsCalibModel");
    QVERIFY(model && model->count() == 3);
    QCOMPARE(model->itemText(0), QString("plumb-bob"));
    QCOMPARE(model->itemText(2), QString("fisheye"));
    QSignalSpy finished(panel, &gui::IntrinsicsPanel::calibrationFinished);
    auto* calibrate = w.findChild<QPushButton*>("intrinsicsCalibrate");
    QVERIFY(calibrate && calibrate->isEnabled());
    QTest::mouseClick(calibrate, Qt::LeftButton);
    // The click returned with the worker running: Calibrate is disabled, Cancel enabled.
    QVERIFY(finished.count() == 1 || !calibrate->isEnabled());
    QVERIFY(finished.count() == 1 || w.findChild<QPushButton*>("intrinsicsCancel")->isEnabled());
    QVERIFY(finished.count() == 1 || finished.wait(120000));
    QVERIFY(finished.at(0).at(0).toBool());
    // Nothing changed until Apply.
    QCOMPARE(w.document()->undoStack()->count(), undoCount);

    auto* views = w.findChild<QTableWidget*>("intrinsicsViews");
    QVERIFY(views);
    QVERIFY2(views->rowCount() >= 8, "most synthetic images are used");
    QStringList highlighted;
    for (int r = 0; r < views->rowCount(); ++r) {
      bool ok = false;
      const double rms = views->item(r, 1)->text().toDouble(&ok);
      QVERIFY(ok);
      QVERIFY(!views->item(r, 0)->text().isEmpty());  // the sample id
      if (views->item(r, 0)->font().bold()) {
        highlighted << views->item(r, 0)->text();
        QVERIFY2(rms > 0.5, qPrintable(views->item(r, 1)->text()));
      } else {
        QVERIFY2(rms > 0.0 && rms < 0.5, qPrintable(views->item(r, 1)->text()));
      }
    }
    // The bent image is the one outlier: highlighted in the table and named in the summary.
    QCOMPARE(highlighted, QStringList{"004"});
    QVERIFY(label(w, "intrinsicsCalibSummary").contains("Outlier images: 004"));
    QVERIFY(label(w, "intrinsicsCalibSummary").contains("RMS"));
    screenshot(&w, "intrinsics-calibrated");

    auto* apply = w.findChild<QPushButton*>("intrinsicsApply");
    QVERIFY(apply && apply->isEnabled());
    QTest::mouseClick(apply, Qt::LeftButton);
    const auto& after = *w.document()->session().camera;
    QCOMPARE(after.source, std::string("calibrated"));
    QVERIFY(after.calibrationRmsPx > 0.0 && after.calibrationRmsPx < 1.0);
    // The simulated truth comes back (rendered images, plumb-bob model): fx within 1 %.
    QVERIFY2(std::abs(after.intrinsics.fx - before.intrinsics.fx) < 0.01 * before.intrinsics.fx,
             qPrintable(QString::number(after.intrinsics.fx)));
    QVERIFY(w.document()->isModified());
    QVERIFY(label(w, "intrinsicsSource").contains("calibrated"));
    QVERIFY(label(w, "intrinsicsRms").contains("px"));
    // The samples keep a pose estimated with the new intrinsics.
    size_t withPose = 0;
    for (const auto& s : w.document()->samples())
      withPose += s.state == session::SampleState::Detected && s.pose.has_value();
    QVERIFY(withPose >= 8);

    w.document()->undoStack()->undo();
    const auto& restored = *w.document()->session().camera;
    QCOMPARE(restored.source, before.source);
    QCOMPARE(restored.intrinsics.fx, before.intrinsics.fx);
    QCOMPARE(restored.intrinsics.distortion, before.intrinsics.distortion);
    QVERIFY(!w.document()->isModified());
    QVERIFY(label(w, "intrinsicsSource").contains("ground truth"));
  }

  // The image overlays project with the session's model: after loading fisheye intrinsics the
  // corners drawn from a sample's pose are the fisheye projection, not a plumb-bob one.
  void theOverlaysUseTheLoadedDistortionModel() {
    QTemporaryDir dir;
    camera::CameraIntrinsics k = opencvCamera();
    k.fx = k.fy = 300.0;
    k.model = camera::DistortionModel::Fisheye;
    k.distortion = {0.06, -0.02, 0.01, -0.004};
    const QString yaml = dir.filePath("fisheye.yaml");
    QVERIFY(camera::saveIntrinsicsOpenCv(yaml.toStdString(), k).isOk());
    gui::MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.openPath(kSample));  // given camera poses, no images: corners drawn from the pose
    gui::IntrinsicsPanel* panel = showPanel(w);
    QVERIFY(panel && panel->loadFile(yaml));
    QCOMPARE(w.document()->session().camera->intrinsics.model, camera::DistortionModel::Fisheye);
    QVERIFY(label(w, "intrinsicsModel").contains("fisheye"));
    QTRY_VERIFY(w.snapshot().cameraKnown);
    const auto& snap = w.snapshot();
    QCOMPARE(snap.camera.model, camera::DistortionModel::Fisheye);
    QVERIFY(!snap.samples.empty());
    const auto& v = snap.samples[0];
    QVERIFY(v.cornersFromPose);
    std::vector<Eigen::Vector3d> inCamera;
    for (const auto& p : snap.target.points) inCamera.push_back(v.cameraFromTarget * p);
    camera::CameraIntrinsics plumbBob = k;
    plumbBob.model = camera::DistortionModel::RadialTangential;
    plumbBob.distortion = {0.06, -0.02, 0.0, 0.0, 0.01};
    const auto fisheye = k.project(inCamera);
    const auto other = plumbBob.project(inCamera);
    QCOMPARE(v.detectedCorners.size(), fisheye.size());
    double worstFisheye = 0.0, worstOther = 0.0;
    for (size_t i = 0; i < fisheye.size(); ++i) {
      const Eigen::Vector2d drawn = v.detectedCorners[i];
      worstFisheye =
          std::max(worstFisheye, std::hypot(drawn.x() - fisheye[i].x, drawn.y() - fisheye[i].y));
      worstOther = std::max(worstOther, std::hypot(drawn.x() - other[i].x, drawn.y() - other[i].y));
    }
    QVERIFY2(worstFisheye < 1e-9, qPrintable(QString::number(worstFisheye)));
    QVERIFY2(worstOther > 1.0, "the two models put the corners apart: the check can fail");
  }

  // Cancel stops the worker; whether it ended first or not, the session is unchanged until Apply.
  void cancellingLeavesTheSessionUnchanged() {
    QTemporaryDir dir;
    QVERIFY(copyProject(kSynthetic, dir));
    gui::MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QSignalSpy opened(&w, &gui::MainWindow::sessionOpened);
    QVERIFY(w.openPath(dir.path()));
    QVERIFY(opened.wait(60000));
    const double fx = w.document()->session().camera->intrinsics.fx;
    const int undoCount = w.document()->undoStack()->count();
    gui::IntrinsicsPanel* panel = showPanel(w);
    QVERIFY(panel);
    auto* model = w.findChild<QComboBox*>("intrinsicsCalibModel");
    model->setCurrentIndex(2);  // fisheye
    QSignalSpy finished(panel, &gui::IntrinsicsPanel::calibrationFinished);
    QVERIFY(panel->startCalibration());
    QTest::mouseClick(w.findChild<QPushButton*>("intrinsicsCancel"), Qt::LeftButton);
    QVERIFY(finished.count() == 1 || finished.wait(120000));
    QVERIFY(!panel->jobRunner()->isBusy());
    qInfo("the calibration %s",
          finished.at(0).at(0).toBool() ? "ended before the cancel" : "was cancelled");
    if (!finished.at(0).at(0).toBool()) {
      QVERIFY(label(w, "intrinsicsCalibSummary").contains("cancelled"));
      QVERIFY(!w.findChild<QPushButton*>("intrinsicsApply")->isEnabled());
    }
    QCOMPARE(w.document()->session().camera->intrinsics.fx, fx);
    QCOMPARE(w.document()->undoStack()->count(), undoCount);
    QVERIFY(!w.document()->isModified());
  }

 private:
  // The whole screen from the first show: the docks are laid out for it (the screenshots).
  static void fullScreen(QWidget& w) {
    if (w.screen() != nullptr) w.resize(w.screen()->availableGeometry().size());
  }

  static void screenshot(QWidget* w, const QString& name) {
    const QString dir = qEnvironmentVariable("HEW_SCREENSHOT_DIR");
    if (dir.isEmpty() || w->screen() == nullptr) return;
    const QSize screen = w->screen()->availableGeometry().size();
    QTest::qWait(600);
    const QString suffix = QString("-%1x%2").arg(screen.width()).arg(screen.height());
    // What the X server shows (QWidget::grab re-renders the VTK view, often before it drew).
    w->screen()->grabWindow(w->winId()).save(dir + "/" + name + suffix + ".png");
    if (auto* dock = w->findChild<QDockWidget*>("dock_intrinsics"))
      dock->grab().save(dir + "/" + name + "-dock" + suffix + ".png");
  }
};

QTEST_MAIN(IntrinsicsPanelTest)
#include "IntrinsicsPanelTest.moc"
