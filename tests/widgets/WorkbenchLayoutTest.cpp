// What a technician reads on the workbench at the two screen sizes of issue 15 (1366×768 and
// 1920×1080): one next-pose suggestion on screen, the 3D camera as it was when a session is
// reopened, 3D labels that cover neither each other nor the legend, the residual columns of the
// samples list in view, and the guided steps and the intrinsics readable without scrolling.
// HEW_SCREENSHOT_DIR=/path writes screenshots.
#include "LiveCollect.h"
#include "Screenshot.h"
#include "SyntheticSamples.h"
#include "VispSession.h"
#include "gui/GuidedPanel.h"
#include "gui/MainWindow.h"
#include "gui/SampleTableModel.h"
#include "widgets/SceneView.h"

#include <QDockWidget>
#include <QLabel>
#include <QListWidget>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>

using namespace hew;

namespace {

using testdata::screenshot;

void addSizes() {
  QTest::addColumn<QSize>("size");
  QTest::newRow("1366x768") << QSize(1366, 768);
  QTest::newRow("1920x1080") << QSize(1920, 1080);
}

QString syntheticSession(const QTemporaryDir& dir, int count) {
  testdata::SyntheticOptions o;
  o.count = count;
  o.corrupted = {4, 11};
  testdata::writePoseCsv(testdata::syntheticSamples(o),
                         dir.filePath("robot_poses.csv").toStdString(),
                         dir.filePath("camera_poses.csv").toStdString());
  return dir.path();
}

bool solve(gui::MainWindow& w) {
  QSignalSpy finished(&w, &gui::MainWindow::solveFinished);
  w.solve();
  return finished.wait(60000) && finished.at(0).at(0).toBool();
}

// The labels on screen (shown, not behind another tab) that carry a next-pose suggestion: the
// policy's instruction, or why there is none.
QStringList suggestionsOnScreen(gui::MainWindow& w) {
  QStringList out;
  for (auto* l : w.findChildren<QLabel*>()) {
    if (!l->isVisible() || l->visibleRegion().isEmpty()) continue;
    const QString t = l->text();
    if (t.contains("orbit the camera") || t.contains("Take a first sample") ||
        t.contains("No move within"))
      out << l->objectName();
  }
  return out;
}

bool inside(const QRect& r, const QRect& in) { return in.contains(r, false); }

// The ViSP set imported into `dir`, opened in `w` at `size` and solved (QVERIFY-style: the
// caller checks QTest::currentTestFailed()).
void showSolvedVisp(gui::MainWindow& w, QTemporaryDir& dir, QSize size) {
  const QString file = dir.filePath("visp.json");
  QCOMPARE(testdata::importVispSession(file), 0);
  w.resize(size);
  w.show();
  QVERIFY(QTest::qWaitForWindowExposed(&w));
  QVERIFY(w.openPath(file));
  QTRY_VERIFY_WITH_TIMEOUT(w.document()->samples().size() == 8, 20000);
  QVERIFY(solve(w));
}

}  // namespace

class WorkbenchLayoutTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    qputenv("HEW_NO_DIALOGS", "1");
    QStandardPaths::setTestModeEnabled(true);
  }
  void init() { QSettings().clear(); }  // the default layout, no remembered cameras

  // One advisor, one suggestion: the guided panel's while no camera and robot are connected,
  // the live panel's (with the distance to go) while they are and it is on screen.
  void oneSuggestionOnScreen() {
    QTemporaryDir dir;
    gui::MainWindow w;
    w.resize(1366, 768);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.openPath(syntheticSession(dir, 12)));
    QVERIFY(solve(w));
    auto* guided = w.findChild<gui::GuidedPanel*>("guidedPanel");
    w.findChild<QDockWidget*>("dock_guided")->raise();
    QTRY_VERIFY(guided->isVisible());
    QTRY_VERIFY_WITH_TIMEOUT(!guided->advicePending() && !guided->suggestionText().isEmpty(),
                             20000);
    QTRY_COMPARE(suggestionsOnScreen(w), QStringList{"nextPose"});
    const QString text = w.findChild<QLabel*>("nextPose")->text();
    QVERIFY2(text.contains("Target:"), qPrintable(text));
    QVERIFY2(text.contains("in tool coordinates"), qPrintable(text));
    QVERIFY2(text.contains("1σ"), qPrintable(text));

    QString why;
    QVERIFY2(testdata::connectSimulatedCell(w, dir.filePath("live"), &why), qPrintable(why));
    QTRY_VERIFY_WITH_TIMEOUT(!w.livePanel()->advicePending(), 20000);
    QTRY_VERIFY(w.livePanel()->findChild<QLabel*>("liveNext")->text().contains("Distance to go"));
    QVERIFY(guided->isVisible());
    QTRY_VERIFY2(suggestionsOnScreen(w) == QStringList{"liveNext"},
                 qPrintable(suggestionsOnScreen(w).join(", ")));
    screenshot(&w, "one-suggestion-live-1366x768");
    // The live panel behind the image: the guided panel shows the suggestion again.
    w.findChild<QDockWidget*>("dock_image")->raise();
    QTRY_VERIFY2(suggestionsOnScreen(w) == QStringList{"nextPose"},
                 qPrintable(suggestionsOnScreen(w).join(", ")));
  }

  // The 3D camera comes back with the session file, from the settings (the file and its
  // modified flag are not touched by a camera move).
  void cameraRestoredOnReopen() {
    QTemporaryDir dir;
    const QString file = dir.filePath("session.json");
    widgets::SceneCamera moved;
    {
      gui::MainWindow w;
      w.resize(1366, 768);
      w.show();
      QVERIFY(QTest::qWaitForWindowExposed(&w));
      QVERIFY(w.openPath(syntheticSession(dir, 10)));
      QVERIFY(w.saveTo(file));  // the session is a file from now on
      QTRY_VERIFY_WITH_TIMEOUT(w.sceneView()->frameCount() > 0, 20000);
      const widgets::SceneCamera framed = w.sceneView()->camera();
      w.sceneView()->orbitCamera(40);
      widgets::SceneCamera c = w.sceneView()->camera();
      c.viewAngleDeg = 0.6 * framed.viewAngleDeg;  // zoomed in
      w.sceneView()->setCamera(c);
      moved = w.sceneView()->camera();
      QVERIFY(!(moved == framed));
      QTest::qWait(200);
      QVERIFY2(!w.document()->isModified(), "a camera move is not an edit of the session");
      QVERIFY(w.saveTo(file));
      w.close();
    }
    gui::MainWindow again;
    again.resize(1366, 768);
    again.show();
    QVERIFY(QTest::qWaitForWindowExposed(&again));
    QVERIFY(again.openPath(file));
    QTRY_VERIFY_WITH_TIMEOUT(again.sceneView()->frameCount() > 0, 20000);
    // The open may finish in a worker (the restore follows it).
    auto close = [&] {
      const auto a = again.sceneView()->camera().toNumbers(), b = moved.toNumbers();
      for (size_t i = 0; i < a.size(); ++i)
        if (std::abs(a[i] - b[i]) > 1e-9) return false;
      return true;
    };
    QTRY_VERIFY_WITH_TIMEOUT(close(), 10000);
    const auto a = again.sceneView()->camera().toNumbers(), b = moved.toNumbers();
    for (size_t i = 0; i < a.size(); ++i)
      QVERIFY2(std::abs(a[i] - b[i]) < 1e-9,
               qPrintable(QString("camera number %1: %2, saved %3").arg(i).arg(a[i]).arg(b[i])));
    QVERIFY(!again.document()->isModified());
  }

  void labelsCoverNoLabelNorTheLegend_data() { addSizes(); }
  void labelsCoverNoLabelNorTheLegend() {
    QFETCH(QSize, size);
    if (!testdata::vispDatasetPresent()) QSKIP("no ViSP data set");
    QTemporaryDir dir;
    gui::MainWindow w;
    showSolvedVisp(w, dir, size);
    if (QTest::currentTestFailed()) return;
    w.selectSample(2);
    for (double turn : {0.0, 60.0, 150.0}) {
      w.sceneView()->orbitCamera(turn);
      w.sceneView()->renderNow();
      const widgets::SceneLabelLayout l = w.sceneView()->labelLayout();
      const QString tag =
          QString("%1x%2, turned %3°: ").arg(size.width()).arg(size.height()).arg(turn);
      QVERIFY2(l.labels.size() >= 2, qPrintable(tag + QString::number(l.labels.size())));
      for (size_t i = 0; i < l.labels.size(); ++i) {
        for (size_t j = i + 1; j < l.labels.size(); ++j)
          QVERIFY2(!l.labels[i].intersects(l.labels[j]),
                   qPrintable(tag + l.texts[int(i)] + " covers " + l.texts[int(j)]));
        for (const QRectF& r : l.reserved)
          QVERIFY2(!l.labels[i].intersects(r),
                   qPrintable(tag + l.texts[int(i)] + " covers the legend or the title"));
      }
    }
    screenshot(&w, "labels-" + QString("%1x%2").arg(size.width()).arg(size.height()));
  }

  void residualColumnsInView_data() { addSizes(); }
  void residualColumnsInView() {
    QFETCH(QSize, size);
    if (!testdata::vispDatasetPresent()) QSKIP("no ViSP data set");
    QTemporaryDir dir;
    gui::MainWindow w;
    showSolvedVisp(w, dir, size);
    if (QTest::currentTestFailed()) return;
    auto* table = w.findChild<QTableView*>("sampleTable");
    QVERIFY(table && table->isVisible());
    QTest::qWait(300);  // the docks fitted to the window
    const QRect viewport = table->viewport()->rect();
    using M = gui::SampleTableModel;
    for (int column :
         {int(M::State), int(M::Reason), int(M::RotationResidual), int(M::TranslationResidual)}) {
      const QRect cell = table->visualRect(table->model()->index(0, column));
      const QString name = table->model()->headerData(column, Qt::Horizontal).toString();
      QVERIFY2(inside(cell, viewport) && cell.width() >= 30,
               qPrintable(QString("%1 at x %2 width %3 in a %4 px viewport")
                              .arg(name)
                              .arg(cell.x())
                              .arg(cell.width())
                              .arg(viewport.width())));
    }
    // The residuals whole, the reason's full text in its tooltip.
    for (int column : {int(M::RotationResidual), int(M::TranslationResidual)}) {
      const QString text = table->model()->index(0, column).data().toString();
      QVERIFY(table->columnWidth(column) >= table->fontMetrics().horizontalAdvance(text));
    }
    for (int row = 0; row < table->model()->rowCount(); ++row) {
      const QModelIndex why = table->model()->index(row, M::Reason);
      QCOMPARE(why.data(Qt::ToolTipRole).toString(), why.data().toString());
    }
    QCOMPARE(table->horizontalScrollBar()->value(), 0);
    screenshot(&w, "samples-" + QString("%1x%2").arg(size.width()).arg(size.height()));
  }

  // At 1366×768: the guided checklist whole (every step's line in view, unelided), and the
  // intrinsics' values (source, K, image size, distortion, RMS) in view without scrolling.
  void crowdedDocksReadableAt1366() {
    QTemporaryDir dir;
    gui::MainWindow w;
    w.resize(1366, 768);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.openPath(syntheticSession(dir, 12)));
    QVERIFY(solve(w));
    w.findChild<QDockWidget*>("dock_guided")->raise();
    auto* guided = w.findChild<gui::GuidedPanel*>("guidedPanel");
    QTRY_VERIFY_WITH_TIMEOUT(!guided->advicePending() && !guided->suggestionText().isEmpty(),
                             20000);
    auto* steps = w.findChild<QListWidget*>("guidedSteps");
    QTRY_COMPARE(steps->count(), 7);
    QTest::qWait(300);
    for (int i = 0; i < steps->count(); ++i) {
      const QRect r = steps->visualItemRect(steps->item(i));
      const QString text = steps->item(i)->text();
      QVERIFY2(inside(r, steps->viewport()->rect()),
               qPrintable(QString("step %1 at y %2–%3 of %4: %5")
                              .arg(i + 1)
                              .arg(r.top())
                              .arg(r.bottom())
                              .arg(steps->viewport()->height())
                              .arg(text)));
      QFont f = steps->item(i)->font();
      const QFontMetrics fm(f);
      const QRect need = fm.boundingRect(QRect(0, 0, r.width(), 10000), Qt::TextWordWrap, text);
      QVERIFY2(need.height() <= r.height() + 1,
               qPrintable(QString("step %1 needs %2 px, has %3: %4")
                              .arg(i + 1)
                              .arg(need.height())
                              .arg(r.height())
                              .arg(text)));
    }
    // The panel fits the dock's width: nothing cut at the right, no sideways scrolling.
    auto* guidedScroll = qobject_cast<QScrollArea*>(guided->parentWidget()->parentWidget());
    QVERIFY(guidedScroll);
    QVERIFY2(guided->width() <= guidedScroll->viewport()->width(),
             qPrintable(QString("the guided panel is %1 px wide in a %2 px dock (its minimum: %3)")
                            .arg(guided->width())
                            .arg(guidedScroll->viewport()->width())
                            .arg(guided->minimumSizeHint().width())));
    screenshot(&w, "guided-steps-1366x768");
    w.findChild<QDockWidget*>("dock_intrinsics")->raise();
    auto* panel = w.findChild<QWidget*>("intrinsicsPanel");
    QTRY_VERIFY(panel->isVisible());
    QTest::qWait(300);
    auto* scroll = qobject_cast<QScrollArea*>(panel->parentWidget()->parentWidget());
    QVERIFY(scroll);
    for (const char* name :
         {"intrinsicsSource", "intrinsicsFocal", "intrinsicsCentre", "intrinsicsSize",
          "intrinsicsSkew", "intrinsicsModel", "intrinsicsRms", "intrinsicsCoefficients"}) {
      auto* value = panel->findChild<QLabel*>(name);
      QVERIFY(value);
      const QRect r(value->mapTo(scroll->viewport(), QPoint(0, 0)), value->size());
      QVERIFY2(inside(r, scroll->viewport()->rect()),
               qPrintable(QString("%1 at y %2–%3 of a %4 px dock")
                              .arg(name)
                              .arg(r.top())
                              .arg(r.bottom())
                              .arg(scroll->viewport()->height())));
    }
    screenshot(&w, "intrinsics-1366x768");
  }
};

QTEST_MAIN(WorkbenchLayoutTest)
#include "WorkbenchLayoutTest.moc"
