// Every error a technician can hit in the window (issue 15) is shown in place (the error banner
// above the 3D view, or the dialog's own banner) and in a warning dialog where it stops an
// action, not only on the status line; it names the file, the line of a parse error, and what
// to do. A failed operation rewrites nothing: the session file stays byte-identical.
#include "DialogAnswer.h"
#include "LiveCollect.h"
#include "ProjectCopy.h"
#include "SyntheticSamples.h"
#include "gui/DocumentCommands.h"
#include "gui/ExportDialog.h"
#include "gui/IntrinsicsPanel.h"
#include "gui/MainWindow.h"

#include <QComboBox>
#include <QCryptographicHash>
#include <QFile>
#include <QFileInfo>
#include <QLineEdit>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using namespace hew;
using testdata::DialogAnswer;

namespace {

const QString kSynthetic = QStringLiteral(HEW_SOURCE_DIR "/projects/synthetic-eye-in-hand");

void writeText(const QString& path, const QByteArray& text) {
  QFile f(path);
  QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
  f.write(text);
}

QByteArray digest(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return {};
  return QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256);
}

QString writeCsvFolder(const QString& dir) {
  testdata::SyntheticOptions o;
  o.count = 12;
  o.corrupted = {};
  testdata::writePoseCsv(testdata::syntheticSamples(o), dir.toStdString() + "/robot_poses.csv",
                         dir.toStdString() + "/camera_poses.csv");
  return dir;
}

// Replaces line `line` (1-based) of a text file.
void breakLine(const QString& path, int line, const QByteArray& text) {
  QFile f(path);
  QVERIFY(f.open(QIODevice::ReadOnly));
  QList<QByteArray> lines = f.readAll().split('\n');
  f.close();
  QVERIFY(line - 1 < lines.size());
  lines[line - 1] = text;
  writeText(path, lines.join('\n'));
}

bool openAndWait(gui::MainWindow& w, const QString& path) {
  QSignalSpy opened(&w, &gui::MainWindow::sessionOpened);
  if (!w.openPath(path)) return false;
  if (opened.count() == 0 && !opened.wait(60000)) return false;
  return opened.at(0).at(0).toBool();
}

// The banner (and the status line) name `file` and contain every piece of `expected`.
#define EXPECT_BANNER(w, file, ...)                                                          \
  do {                                                                                       \
    const QString banner = (w).errorBanner();                                                \
    QVERIFY2(banner.contains(QFileInfo(file).fileName()), qPrintable("no file: " + banner)); \
    for (const char* piece : {__VA_ARGS__})                                                  \
      QVERIFY2(banner.contains(QLatin1String(piece)), qPrintable(piece + (": " + banner)));  \
    QCOMPARE((w).lastMessage(), banner);                                                     \
  } while (false)

}  // namespace

class ErrorReportTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    qputenv("HEW_NO_DIALOGS", "1");
    QStandardPaths::setTestModeEnabled(true);
  }

  // A session file with a syntax error on line 3: the dialog and the banner say where.
  void brokenSessionJsonNamesTheFileAndLine() {
    QTemporaryDir dir;
    const QString bad = dir.filePath("broken.json");
    writeText(bad,
              "{\n \"format\": \"handeye-workbench-session\",\n \"schema_version\": 1,,\n"
              " \"samples\": []\n}\n");
    const QByteArray before = digest(bad);
    gui::MainWindow w;
    w.show();
    DialogAnswer answer(QMessageBox::Ok);
    QVERIFY(!w.openPath(bad));
    QCOMPARE(answer.count(), 1);
    QVERIFY2(answer.last().contains("broken.json") && answer.last().contains("line 3"),
             qPrintable(answer.last()));
    EXPECT_BANNER(w, bad, "line 3", "fix");
    QCOMPARE(digest(bad), before);
  }

  void csvWithABadRowNamesTheFileAndLine() {
    QTemporaryDir dir;
    writeCsvFolder(dir.path());
    breakLine(dir.filePath("camera_poses.csv"), 5, "s003,0.1,zero,0.3,0,0,0,1");
    const QByteArray before = digest(dir.filePath("camera_poses.csv"));
    gui::MainWindow w;
    w.show();
    QVERIFY(!w.openPath(dir.path()));
    EXPECT_BANNER(w, "camera_poses.csv", "line 5");
    // The same file imported into an open session: the same message, nothing imported.
    QTemporaryDir good;
    QVERIFY(openAndWait(w, writeCsvFolder(good.path())));
    w.importCsv(good.filePath("robot_poses.csv"), dir.filePath("camera_poses.csv"));
    EXPECT_BANNER(w, "camera_poses.csv", "line 5");
    QCOMPARE(w.document()->samples().size(), size_t(12));
    QVERIFY(!w.document()->isModified());
    QCOMPARE(digest(dir.filePath("camera_poses.csv")), before);
  }

  void brokenEasyHandEyeImportNamesTheFileAndLine() {
    QTemporaryDir dir;
    const QString bad = dir.filePath("cell.samples");
    writeText(bad, "samples:\n  - robot:\n      translation: {x: 1, y: 2, z: [\n");
    gui::MainWindow w;
    w.show();
    w.importEasyHandEye(bad);
    EXPECT_BANNER(w, bad, "line 4");  // the flow left open at the end (line 4)
    QVERIFY(w.document()->samples().empty());
  }

  // A session whose image is missing opens (the other samples are usable) and says, in
  // place, which image is missing and what to do.
  void missingImageIsNamedInPlace() {
    QTemporaryDir dir;
    QVERIFY(testdata::copyProject(kSynthetic, dir));
    const QStringList images = QDir(dir.filePath("images")).entryList(QDir::Files, QDir::Name);
    QVERIFY(images.size() > 3);
    QVERIFY(QFile::remove(dir.filePath("images/" + images[2])));
    const QString file = dir.filePath("session.json");
    const QByteArray before = digest(file);
    gui::MainWindow w;
    w.show();
    QVERIFY(openAndWait(w, file));
    EXPECT_BANNER(w, images[2], "session.json", "put the image back");
    QCOMPARE(digest(file), before);
  }

  void unreadableIntrinsicsNamesTheFile() {
    QTemporaryDir dir;
    const QString bad = dir.filePath("camera.yaml");
    writeText(bad, "%YAML:1.0\n---\ncamera_matrix: !!opencv-matrix\n   rows: 3\n   cols: [\n");
    gui::MainWindow w;
    w.show();
    QTRY_VERIFY(w.findChild<gui::IntrinsicsPanel*>() != nullptr);
    auto* panel = w.findChild<gui::IntrinsicsPanel*>();
    QVERIFY(!panel->loadFile(bad));
    QVERIFY2(panel->bannerText().contains("camera.yaml"), qPrintable(panel->bannerText()));
    QVERIFY2(panel->bannerText().contains("Choose"), qPrintable(panel->bannerText()));
  }

  // Save to a path whose folder is a file: the dialog and banner say what to do; the session
  // stays modified and its own file untouched.
  void unwritableSavePathSaysWhatToDo() {
    QTemporaryDir dir;
    writeCsvFolder(dir.path());
    gui::MainWindow w;
    w.show();
    QVERIFY(openAndWait(w, dir.path()));
    QVERIFY(w.saveTo(dir.filePath("session.json")));
    const QByteArray before = digest(dir.filePath("session.json"));
    w.document()->undoStack()->push(new gui::SetExcludedCommand(w.document(), {1}, true, "x"));
    const QString target = dir.filePath("robot_poses.csv/session.json");
    DialogAnswer answer(QMessageBox::Ok);
    QVERIFY(!w.saveTo(target));
    QCOMPARE(answer.count(), 1);
    QVERIFY2(answer.last().contains("robot_poses.csv/session.json"), qPrintable(answer.last()));
    EXPECT_BANNER(w, target, "Save As");
    QVERIFY(w.document()->isModified());
    QCOMPARE(w.document()->filePath(), dir.filePath("session.json"));
    QCOMPARE(digest(dir.filePath("session.json")), before);
  }

  void failedExportAndReportNameTheirFile() {
    QTemporaryDir dir;
    writeCsvFolder(dir.path());
    gui::MainWindow w;
    w.show();
    QVERIFY(openAndWait(w, dir.path()));
    QVERIFY(w.saveTo(dir.filePath("session.json")));
    QSignalSpy solved(&w, &gui::MainWindow::solveFinished);
    w.solve();
    QVERIFY(solved.wait(60000));
    QVERIFY(w.saveTo(dir.filePath("session.json")));
    const QByteArray before = digest(dir.filePath("session.json"));
    gui::ExportDialog* dialog = w.openExportDialog();
    QVERIFY(dialog);
    auto* output = dialog->findChild<QLineEdit*>("exportOutput");
    QVERIFY(output);
    output->setText(dir.filePath("robot_poses.csv/out.yaml"));
    QVERIFY(!dialog->exportNow());
    QVERIFY2(dialog->banner().contains("robot_poses.csv/out.yaml"), qPrintable(dialog->banner()));
    dialog->close();
    // The report into a "folder" that is a file.
    QSignalSpy written(&w, &gui::MainWindow::reportWritten);
    w.writeReport(dir.filePath("robot_poses.csv"));
    QVERIFY(written.wait(60000));
    QCOMPARE(written.at(0).at(0).toBool(), false);
    EXPECT_BANNER(w, "robot_poses.csv", "report");
    QCOMPARE(digest(dir.filePath("session.json")), before);
  }

  // Two samples: the error is in the banner, not only on the status line.
  void tooFewSamplesIsShownInPlace() {
    QTemporaryDir dir;
    testdata::SyntheticOptions o;
    o.count = 2;
    o.corrupted = {};
    testdata::writePoseCsv(testdata::syntheticSamples(o),
                           dir.filePath("robot_poses.csv").toStdString(),
                           dir.filePath("camera_poses.csv").toStdString());
    gui::MainWindow w;
    w.show();
    QVERIFY(openAndWait(w, dir.path()));
    w.solve();
    QVERIFY2(w.errorBanner().contains("At least 3"), qPrintable(w.errorBanner()));
  }

  // Samples imported into a window and never saved are not replaced by a new live session:
  // the sample is refused, the banner says to save first, and nothing is written.
  void liveSampleOverUnsavedSamplesIsRefused() {
    QTemporaryDir dir, live;
    writeCsvFolder(dir.path());
    gui::MainWindow w;
    w.show();
    w.importCsv(dir.filePath("robot_poses.csv"), dir.filePath("camera_poses.csv"));
    QCOMPARE(w.document()->samples().size(), size_t(12));
    QVERIFY(w.document()->filePath().isEmpty());
    QString why;
    QVERIFY2(testdata::connectSimulatedCell(w, live.path(), &why), qPrintable(why));
    w.livePanel()->takeSample();
    QTest::qWait(500);
    QCOMPARE(w.document()->samples().size(), size_t(12));
    QVERIFY(w.document()->filePath().isEmpty());
    QVERIFY(!QFileInfo::exists(live.filePath("session.json")));
    EXPECT_BANNER(w, "12 samples", "Save As");
  }
};

QTEST_MAIN(ErrorReportTest)
#include "ErrorReportTest.moc"
