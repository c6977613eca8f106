// Autosave and recovery for every kind of session the window opens (issue 15): a saved session
// file, a folder of pose CSV files, an easy_handeye import never saved, a new session never
// saved. A crash is simulated by writing the autosave and destroying the window without a
// close. The window's real message boxes are shown and answered (DialogAnswer.h), so the
// tests see exactly what a technician is asked.
#include "DialogAnswer.h"
#include "LiveCollect.h"
#include "ProjectCopy.h"
#include "SyntheticSamples.h"
#include "gui/DocumentCommands.h"
#include "gui/MainWindow.h"
#include "session/EasyHandEye.h"
#include "session/SessionImport.h"

#include <QFile>
#include <QFileInfo>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <fstream>
#include <memory>

using namespace hew;
using testdata::DialogAnswer;

namespace {

const QString kSynthetic = QStringLiteral(HEW_SOURCE_DIR "/projects/synthetic-eye-in-hand");

QString writeCsvFolder(const QTemporaryDir& dir) {
  testdata::SyntheticOptions o;
  o.count = 12;
  o.corrupted = {};
  testdata::writePoseCsv(testdata::syntheticSamples(o),
                         dir.filePath("robot_poses.csv").toStdString(),
                         dir.filePath("camera_poses.csv").toStdString());
  return dir.path();
}

bool openAndWait(gui::MainWindow& w, const QString& path) {
  QSignalSpy opened(&w, &gui::MainWindow::sessionOpened);
  if (!w.openPath(path)) return false;
  if (opened.count() == 0 && !opened.wait(60000)) return false;
  return opened.at(0).at(0).toBool();
}

bool solveAndWait(gui::MainWindow& w) {
  QSignalSpy finished(&w, &gui::MainWindow::solveFinished);
  w.solve();
  if (finished.count() == 0 && !finished.wait(60000)) return false;
  return finished.at(0).at(0).toBool();
}

// An edit, a result, then the autosave timer's write and a crash (no close, no save).
void editSolveAndCrash(std::unique_ptr<gui::MainWindow> w, size_t excluded) {
  auto* doc = w->document();
  doc->undoStack()->push(new gui::SetExcludedCommand(doc, {excluded}, true, "crash test"));
  QVERIFY(solveAndWait(*w));
  QVERIFY(doc->result().has_value());
  QVERIFY(doc->isModified());
  QVERIFY(w->writeAutosave());
  QVERIFY(QFileInfo::exists(w->autosavePath()));
  w.reset();  // destroyed without closeEvent: what a crash leaves behind
}

// The recovered document: the exclusion and the result are back, as an unsaved edit.
void expectRecovered(gui::MainWindow& w, size_t excluded) {
  const auto& samples = w.document()->samples();
  QVERIFY(excluded < samples.size());
  QCOMPARE(samples[excluded].state, session::SampleState::Excluded);
  QCOMPARE(QString::fromStdString(samples[excluded].reason), QString("crash test"));
  QVERIFY(w.document()->result().has_value());
  QVERIFY(w.document()->report() != nullptr);
  QVERIFY(w.document()->isModified());
}

std::unique_ptr<gui::MainWindow> newWindow() {
  auto w = std::make_unique<gui::MainWindow>();
  w->show();
  return w;
}

// An edit, a result and a crash (editSolveAndCrash) after opening `source` (a session file
// or a CSV folder) in a new window.
void openEditSolveAndCrash(const QString& source, size_t excluded) {
  auto w = newWindow();
  QVERIFY(openAndWait(*w, source));
  editSolveAndCrash(std::move(w), excluded);
}

}  // namespace

class AutosaveTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    qputenv("HEW_NO_DIALOGS", "1");
    QStandardPaths::setTestModeEnabled(true);
  }

  void init() {
    QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/autosave")
        .removeRecursively();
  }

  void savedSessionFileRecoversAfterACrash() {
    QTemporaryDir dir;
    QVERIFY(testdata::copyProject(kSynthetic, dir));
    const QString file = dir.filePath("session.json");
    openEditSolveAndCrash(file, 2);
    if (QTest::currentTestFailed()) return;
    DialogAnswer answer(QMessageBox::Yes);
    auto w = newWindow();
    QVERIFY(openAndWait(*w, file));
    QCOMPARE(answer.count(), 1);
    QVERIFY2(answer.last().contains("Recover"), qPrintable(answer.last()));
    QVERIFY2(answer.last().contains("session.json"), qPrintable(answer.last()));
    expectRecovered(*w, 2);
    if (QTest::currentTestFailed()) return;
  }

  void csvFolderRecoversAfterACrash() {
    QTemporaryDir dir;
    const QString folder = writeCsvFolder(dir);
    openEditSolveAndCrash(folder, 3);
    if (QTest::currentTestFailed()) return;
    DialogAnswer answer(QMessageBox::Yes);
    auto w = newWindow();
    QVERIFY(openAndWait(*w, folder));
    QCOMPARE(answer.count(), 1);
    expectRecovered(*w, 3);
    if (QTest::currentTestFailed()) return;
  }

  void easyHandEyeImportRecoversAfterACrash() {
    QTemporaryDir dir;
    auto opened = session::openSession(writeCsvFolder(dir).toStdString());
    QVERIFY(static_cast<bool>(opened));
    auto text = session::easyHandEyeSamplesText(opened->session, session::EasyHandEyeFrames{});
    QVERIFY2(static_cast<bool>(text), text ? "" : text.status().message().c_str());
    const QString yaml = dir.filePath("cell.samples");
    std::ofstream(yaml.toStdString()) << *text;
    {
      auto w = newWindow();
      w->importEasyHandEye(yaml);
      QCOMPARE(w->document()->samples().size(), size_t(12));
      QVERIFY(w->document()->filePath().isEmpty());  // never saved
      editSolveAndCrash(std::move(w), 4);
      if (QTest::currentTestFailed()) return;
    }
    DialogAnswer answer(QMessageBox::Yes);
    auto w = newWindow();
    w->importEasyHandEye(yaml);
    QCOMPARE(answer.count(), 1);
    expectRecovered(*w, 4);
    if (QTest::currentTestFailed()) return;
  }

  // A new session (File ▸ New, samples added, never saved) comes back at the next start.
  void newUnsavedSessionRecoversAtTheNextStart() {
    QTemporaryDir dir;
    writeCsvFolder(dir);
    {
      auto w = newWindow();
      w->importCsv(dir.filePath("robot_poses.csv"), dir.filePath("camera_poses.csv"));
      QCOMPARE(w->document()->samples().size(), size_t(12));
      QVERIFY(w->document()->filePath().isEmpty());
      editSolveAndCrash(std::move(w), 5);
      if (QTest::currentTestFailed()) return;
    }
    DialogAnswer answer(QMessageBox::Yes);
    auto w = newWindow();
    w->offerRecovery();  // what the start without a session does (GuiMain)
    QCOMPARE(answer.count(), 1);
    expectRecovered(*w, 5);
    if (QTest::currentTestFailed()) return;
  }

  // Samples collected live on the simulated cell (their session is created in a new folder
  // and each sample written to it), then edited and solved: the edit and result come back.
  void liveCollectedSessionRecoversAfterACrash() {
    QTemporaryDir dir;
    const QString folder = dir.filePath("live");
    size_t usable = 0;
    {
      auto w = newWindow();
      QVERIFY(QTest::qWaitForWindowExposed(w.get()));
      QString why;
      QVERIFY2(testdata::connectSimulatedCell(*w, folder, &why), qPrintable(why));
      const auto collected = testdata::collectInSimulatedCell(*w, 6);
      QVERIFY2(collected.failure.isEmpty(), qPrintable(collected.failure));
      w->livePanel()->acquisition()->disconnectSources();
      while (w->document()->samples()[usable].state != session::SampleState::Detected) ++usable;
      QCOMPARE(w->document()->filePath(), QDir(folder).filePath("session.json"));
      editSolveAndCrash(std::move(w), usable);
      if (QTest::currentTestFailed()) return;
    }
    DialogAnswer answer(QMessageBox::Yes);
    auto w = newWindow();
    QVERIFY(openAndWait(*w, QDir(folder).filePath("session.json")));
    QCOMPARE(answer.count(), 1);
    expectRecovered(*w, usable);
  }

  // Save As to a new file: neither the old source's autosave nor the new file's prompts.
  void saveAsLeavesNoStalePrompt() {
    QTemporaryDir dir, target;
    const QString folder = writeCsvFolder(dir);
    const QString saved = target.filePath("saved.json");
    QString oldAutosave;
    {
      auto w = newWindow();
      QVERIFY(openAndWait(*w, folder));
      auto* doc = w->document();
      doc->undoStack()->push(new gui::SetExcludedCommand(doc, {1}, true, "before save as"));
      QVERIFY(w->writeAutosave());
      oldAutosave = w->autosavePath();
      QVERIFY(w->saveTo(saved));
      QVERIFY(!QFileInfo::exists(oldAutosave));
      QVERIFY(!QFileInfo::exists(w->autosavePath()));
      // An edit after the save, autosaved, then undone: the document is its file again.
      doc->undoStack()->push(new gui::SetExcludedCommand(doc, {2}, true, "undone"));
      QVERIFY(w->writeAutosave());
      doc->undoStack()->undo();
      QVERIFY(!doc->isModified());
      QVERIFY(w->close());
    }
    DialogAnswer answer(QMessageBox::Yes);
    for (const QString& path : {folder, saved}) {
      auto w = newWindow();
      QVERIFY(openAndWait(*w, path));
      QVERIFY2(answer.count() == 0, qPrintable(path + ": " + answer.last()));
      QVERIFY(!w->document()->isModified());
    }
    // The same for a new session saved under a name: no untitled autosave is left.
    {
      auto w = newWindow();
      w->importCsv(dir.filePath("robot_poses.csv"), dir.filePath("camera_poses.csv"));
      QVERIFY(w->writeAutosave());
      const QString untitled = w->autosavePath();
      QVERIFY(w->saveTo(target.filePath("new.json")));
      QVERIFY(!QFileInfo::exists(untitled));
    }
    auto w = newWindow();
    w->offerRecovery();
    QCOMPARE(answer.count(), 0);
  }

  void cleanCloseRemovesTheAutosave() {
    QTemporaryDir dir;
    const QString folder = writeCsvFolder(dir);
    DialogAnswer answer(QMessageBox::Discard);
    {
      // Closed with unsaved changes, the technician discards them.
      gui::MainWindow w;
      w.show();
      QVERIFY(openAndWait(w, folder));
      w.document()->undoStack()->push(new gui::SetExcludedCommand(w.document(), {1}, true, "x"));
      QVERIFY(w.writeAutosave());
      QVERIFY(w.close());
      QCOMPARE(answer.count(), 1);
      QVERIFY(!QFileInfo::exists(w.autosavePath()));
    }
    {
      // The edits were undone before the close: nothing to ask, the autosave is stale.
      gui::MainWindow w;
      w.show();
      QVERIFY(openAndWait(w, folder));
      w.document()->undoStack()->push(new gui::SetExcludedCommand(w.document(), {1}, true, "x"));
      QVERIFY(w.writeAutosave());
      w.document()->undoStack()->undo();
      QVERIFY(w.close());
      QCOMPARE(answer.count(), 1);
      QVERIFY(!QFileInfo::exists(w.autosavePath()));
    }
  }

  // Declined recovery: the autosave is deleted (MainWindow.h), the file's state is shown, and
  // the next opening asks nothing.
  void declinedRecoveryDeletesTheAutosave() {
    QTemporaryDir dir;
    const QString folder = writeCsvFolder(dir);
    openEditSolveAndCrash(folder, 3);
    if (QTest::currentTestFailed()) return;
    DialogAnswer answer(QMessageBox::No);
    {
      auto w = newWindow();
      QVERIFY(openAndWait(*w, folder));
      QCOMPARE(answer.count(), 1);
      QVERIFY(!QFileInfo::exists(w->autosavePath()));
      QVERIFY(w->document()->samples()[3].state != session::SampleState::Excluded);
      QVERIFY(!w->document()->result().has_value());
      QVERIFY(!w->document()->isModified());
      w.reset();
    }
    auto w = newWindow();
    QVERIFY(openAndWait(*w, folder));
    QCOMPARE(answer.count(), 1);
  }

  // The autosave holds what the file holds (written, then the file saved by another way):
  // nothing to recover, no prompt.
  void anAutosaveEqualToTheFileIsNotOffered() {
    QTemporaryDir dir;
    const QString folder = writeCsvFolder(dir);
    {
      auto w = newWindow();
      QVERIFY(openAndWait(*w, folder));
      QVERIFY(w->writeAutosave());
      w.reset();
    }
    DialogAnswer answer(QMessageBox::Yes);
    auto w = newWindow();
    QVERIFY(openAndWait(*w, folder));
    QCOMPARE(answer.count(), 0);
    QVERIFY(!QFileInfo::exists(w->autosavePath()));
  }
};

QTEST_MAIN(AutosaveTest)
#include "AutosaveTest.moc"
