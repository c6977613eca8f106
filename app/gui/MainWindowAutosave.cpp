// MainWindow's autosave and recovery. Every session has one autosave file, named after its
// source (SessionDocument::source(): the session file, the CSV folder or easy_handeye file it
// was imported from, or "untitled" for a new session), written every 30 s while the document
// has unsaved changes. It is removed when it is stale: on a save (under the old name and the
// new), on a close or a replacement with nothing unsaved, when a discard or a declined
// recovery says so, and when the document is back at its file's state (undone edits).
#include "gui/DocumentCommands.h"
#include "gui/MainWindow.h"
#include "session/SessionJson.h"

#include <QCryptographicHash>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QMessageBox>
#include <QStandardPaths>

namespace hew::gui {

bool dialogsEnabled();  // MainWindow.cpp

namespace {

// When `path` last changed: a file's time, or for a folder (of pose CSV files) the newest of
// the folder and the files in it.
QDateTime newestModification(const QString& path) {
  const QFileInfo info(path);
  QDateTime newest = info.lastModified();
  if (info.isDir())
    for (const QFileInfo& f : QDir(path).entryInfoList(QDir::Files))
      newest = std::max(newest, f.lastModified());
  return newest;
}

}  // namespace

QString MainWindow::autosavePath() const {
  const QString dir =
      QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/autosave";
  const QString key = doc_.source().isEmpty() ? QString("untitled") : doc_.source();
  const QString hash =
      QCryptographicHash::hash(key.toUtf8(), QCryptographicHash::Sha1).toHex().left(12);
  return dir + "/" + hash + ".session.json";
}

bool MainWindow::writeAutosave() {
  const QString p = autosavePath();
  QDir().mkpath(QFileInfo(p).absolutePath());
  if (!session::saveSession(p.toStdString(), doc_.session())) return false;
  // The document was renamed since its last autosave (a live session got its folder): the
  // autosave under the old name is this document's too, and stale.
  if (!ownedAutosave_.isEmpty() && ownedAutosave_ != p) QFile::remove(ownedAutosave_);
  ownedAutosave_ = p;
  return true;
}

void MainWindow::onAutosaveTimer() {
  if (doc_.isModified())
    writeAutosave();
  else
    dropStaleAutosave();
}

void MainWindow::dropStaleAutosave() {
  if (doc_.isModified() || ownedAutosave_.isEmpty()) return;
  QFile::remove(ownedAutosave_);
  ownedAutosave_.clear();
}

void MainWindow::removeAutosave() {
  QFile::remove(autosavePath());
  if (!ownedAutosave_.isEmpty()) QFile::remove(ownedAutosave_);
  ownedAutosave_.clear();
}

bool MainWindow::recoverAutosave() {
  const QString path = autosavePath();
  auto recovered = session::loadSession(path.toStdString());
  if (!recovered) {
    if (QFileInfo::exists(path))
      reportError(tr("The autosave %1 cannot be read: %2. Nothing was recovered; the file is "
                     "kept for inspection (delete it when the session is fine).")
                      .arg(path, QString::fromStdString(recovered.status().message())));
    else
      setMessage(tr("No autosave for this session"), true);
    return false;
  }
  adoptRecovered(std::move(*recovered), path);
  return true;
}

void MainWindow::adoptRecovered(session::Session recovered, const QString& path) {
  // The recovered session goes on the undo stack: it can be undone, and saved.
  doc_.undoStack()->push(new RecoverSessionCommand(&doc_, std::move(recovered)));
  ownedAutosave_ = path;
  setMessage(tr("Recovered the autosave (%1 samples%2): save to keep it")
                 .arg(doc_.samples().size())
                 .arg(doc_.result() ? tr(", with its result") : QString()));
}

void MainWindow::offerRecovery() {
  const QString path = autosavePath();
  if (!QFileInfo::exists(path)) return;
  auto saved = session::loadSession(path.toStdString());
  if (!saved) {
    reportError(tr("The autosave %1 of this session cannot be read: %2. It is kept for "
                   "inspection; delete it when the session is fine.")
                    .arg(path, QString::fromStdString(saved.status().message())));
    return;
  }
  // Nothing the opened session lacks (an edit undone before a crash, or saved since): stale.
  if (session::sessionToJson(*saved) == session::sessionToJson(doc_.session())) {
    QFile::remove(path);
    return;
  }
  // The source changed after the autosave was written (saved elsewhere, or a live sample
  // written to it): the autosave is older than what was opened, and not offered.
  const QString source = doc_.source();
  if (!source.isEmpty() && QFileInfo(path).lastModified() < newestModification(source)) return;
  if (!dialogsEnabled()) return;  // File ▸ Recover Autosave still can
  const QString what = source.isEmpty() ? tr("a new session that was never saved") : source;
  const auto answer = QMessageBox::question(
      this, tr("Recover unsaved changes?"),
      tr("An autosave of %1 holds changes that were never saved (%2 samples%3): the workbench "
         "stopped before they were saved.\n\nRecover them? (No deletes the autosave and keeps "
         "the session as it was saved.)")
          .arg(what)
          .arg(saved->samples.size())
          .arg(saved->result ? tr(", with a result") : QString()));
  if (answer == QMessageBox::Yes)
    adoptRecovered(std::move(*saved), path);  // read once, above
  else
    QFile::remove(path);
}

}  // namespace hew::gui
