// MainWindow's file lifecycle (open, prepare, save, autosave, recovery, recent files), its
// jobs (prepare and solve through core/jobs in the JobRunner), and drag and drop. Imports and
// exports are in MainWindowTransfer.cpp; the shell (docks, menus, refresh, selection) in
// MainWindow.cpp.
#include "gui/DocumentCommands.h"
#include "gui/MainWindow.h"
#include "gui/ResultPanel.h"
#include "gui/SolverPanel.h"
#include "jobs/Calibration.h"
#include "session/SessionImport.h"
#include "session/SessionJson.h"
#include "widgets/SceneView.h"
#include "widgets/VtkView.h"

#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QItemSelectionModel>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QMimeData>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QTableView>

namespace hew::gui {

bool dialogsEnabled();  // MainWindow.cpp

namespace {

constexpr int kMaxRecent = 8;

// What the prepare job hands back.
struct Prepared {
  session::Session session;
  QString file, title, recent, summary;
  std::shared_ptr<widgets::SceneSnapshot> snapshot;
};

// What the solve job hands back: the result and the snapshot of the document with it.
struct Solved {
  session::CalibrationResult result;
  std::shared_ptr<widgets::SceneSnapshot> snapshot;
};

QString summaryOf(const session::PipelineReport& r) {
  QString s = QString("%1 detected, %2 rejected, %3 excluded")
                  .arg(r.detected)
                  .arg(r.rejected)
                  .arg(r.excluded);
  if (r.intrinsicsCalibrated)
    s += QString("; intrinsics calibrated (RMS %1 px)").arg(r.intrinsicsRmsPx, 0, 'f', 3);
  for (const auto& m : r.messages) s += "\n" + QString::fromStdString(m);
  return s;
}

}  // namespace

bool MainWindow::openPath(const QString& path) {
  if (job_.isBusy()) {
    job_.cancel();
    setMessage(tr("A %1 job was running: it is being cancelled, open the session again when it has "
                  "stopped")
                   .arg(job_.name()),
               true);
    emit sessionOpened(false);
    return false;
  }
  // Readers return Status values; a library exception that one failed to translate (or an
  // allocation failure on a huge file) becomes the same error dialog, never an abort.
  Expected<session::OpenedSession> opened = Status::internal("not opened");
  try {
    opened = session::openSession(path.toStdString());
  } catch (const std::bad_alloc&) {
    opened = Status::ioError("not enough memory to read " + path.toStdString());
  } catch (const std::exception& e) {
    opened = Status::invalidInput(path.toStdString() + ": " + e.what());
  }
  if (!opened) {
    // The core's message names the file, the line of a parse error and what to do.
    const QString why = QString::fromStdString(opened.status().message());
    reportError(tr("Cannot open %1: %2").arg(QDir::toNativeSeparators(path), why),
                tr("Cannot open %1").arg(QFileInfo(path).fileName()));
    emit sessionOpened(false);
    return false;
  }
  const QString file = opened->imported ? QString() : QString::fromStdString(opened->file);
  const QString title = QString::fromStdString(opened->title);
  if (!jobs::needsPreparation(opened->session)) {
    finishOpen(std::move(opened->session), file, title, QFileInfo(path).absoluteFilePath());
    return true;
  }
  startPrepare(std::move(opened->session), file, title);
  return true;
}

void MainWindow::startPrepare(session::Session s, const QString& sessionFile,
                              const QString& title) {
  // Detection, intrinsics and poses take seconds: a worker, with progress and cancel; the
  // current document stays until the prepared session replaces it.
  const std::string file = sessionFile.toStdString();
  job_.start("open",
             [s = std::move(s), file, sessionFile, title](
                 ProgressSink& progress, const StopToken& stop) mutable -> JobOutput {
               session::PipelineReport report;
               Status st = jobs::prepareSession(s, file, session::PipelineOptions{}, report,
                                                progress, stop);
               if (!st) return {st, {}};
               auto out = std::make_shared<Prepared>();
               out->session = std::move(s);
               out->file = sessionFile;
               out->title = title;
               out->recent = sessionFile;
               out->summary = summaryOf(report);
               widgets::SnapshotInput in;
               in.session = &out->session;
               in.sessionDir = QFileInfo(sessionFile).absolutePath().toStdString();
               in.title = title.toStdString();
               in.result = out->session.result ? &*out->session.result : nullptr;
               out->snapshot = std::make_shared<widgets::SceneSnapshot>(widgets::makeSnapshot(in));
               // A Cancel during the views' snapshot still cancels: nothing is replaced.
               if (stop.stopRequested()) return {Status::cancelled("the open was cancelled"), {}};
               return {Status::ok(), out};
             });
  preparing_ = sessionFile;
  progress_->setValue(0);
  progress_->show();
  cancel_->show();
  setMessage(tr("Detecting the target in %1…").arg(sessionFile));
}

void MainWindow::onPrepareFinished(const JobOutput& out) {
  if (!out.status) {
    const QString why = QString::fromStdString(out.status.message());
    const bool cancelled = out.status.code() == StatusCode::Cancelled;
    if (cancelled)
      setMessage(tr("Opening cancelled: the current session is unchanged"));
    else
      reportError(tr("Cannot open %1: %2. The current session is unchanged.")
                      .arg(QDir::toNativeSeparators(preparing_), why),
                  tr("Cannot open %1").arg(QFileInfo(preparing_).fileName()));
    emit sessionOpened(false);
    return;
  }
  auto p = std::any_cast<std::shared_ptr<Prepared>>(out.value);
  precomputed_ = p->snapshot;
  finishOpen(std::move(p->session), p->file, p->title, p->recent);
  // Detections and poses were added: the document differs from the file until saved.
  if (!p->summary.isEmpty() && errorBanner().isEmpty())  // else the rejected samples stay said
    setMessage(tr("Opened %1 — %2").arg(p->file, p->summary.section('\n', 0, 0)));
}

void MainWindow::finishOpen(session::Session s, const QString& sessionFile, const QString& title,
                            const QString& recentPath, const QString& source) {
  dropStaleAutosave();  // the replaced document's, when it had nothing unsaved
  doc_.adopt(std::move(s), sessionFile, title,
             !source.isEmpty()       ? source
             : !recentPath.isEmpty() ? recentPath
                                     : sessionFile);
  selected_ = -1;
  if (!recentPath.isEmpty()) addRecent(recentPath);
  clearErrorBanner();
  reportRejected();
  offerRecovery();
  refresh();
  scene_->resetCamera();
  // The sample selected when the session was last open.
  if (!sessionFile.isEmpty()) {
    const QString id = QSettings().value(sessionSettingKey("selection", sessionFile)).toString();
    for (size_t i = 0; i < doc_.samples().size() && !id.isEmpty(); ++i)
      if (QString::fromStdString(doc_.samples()[i].id) == id) selectSample(static_cast<int>(i));
  }
  // A session saved with its result opens on it (the review: "Not solved yet" was on top).
  if (doc_.result())
    if (auto* resultDock = findChild<QDockWidget*>("dock_result")) resultDock->raise();
  emit sessionOpened(true);
}

// What opening said: the sample count, and the rejected samples in the banner with the first
// one's reason (a missing image names its path) and what to do.
void MainWindow::reportRejected() {
  const QString name = doc_.filePath().isEmpty() ? doc_.title() : doc_.filePath();
  size_t rejected = 0;
  std::string firstReason;
  for (const auto& x : doc_.samples())
    if (x.state == session::SampleState::Rejected && rejected++ == 0)
      firstReason = x.id + ": " + x.reason;
  const QString opened = tr("Opened %1 (%2 samples)%3")
                             .arg(QDir::toNativeSeparators(name))
                             .arg(doc_.samples().size())
                             .arg(doc_.result() ? tr(", with its saved result") : QString());
  if (rejected == 0) {
    setMessage(opened);
    return;
  }
  reportError(opened + tr(": %1 rejected (the Why column says why), e.g. %2. For a missing or "
                          "unreadable image, put the image back at that path (next to %3) and "
                          "open the session again; else exclude or remove the sample.")
                           .arg(rejected)
                           .arg(QString::fromStdString(firstReason), QFileInfo(name).fileName()));
}

bool MainWindow::saveTo(const QString& path) {
  const QString oldAutosave = autosavePath();
  if (Status st = doc_.save(path); !st) {
    reportError(tr("Cannot save %1: %2. Nothing was written and the session is still open: "
                   "choose another folder (File ▸ Save As…) or make this one writable.")
                    .arg(QDir::toNativeSeparators(path), QString::fromStdString(st.message())),
                tr("Cannot save %1").arg(QFileInfo(path).fileName()));
    return false;
  }
  // Both the autosave of the old name (Save As) and of the new one are stale now.
  QFile::remove(oldAutosave);
  removeAutosave();
  addRecent(doc_.filePath());
  setMessage(tr("Saved %1").arg(doc_.filePath()));
  updateTitle();
  return true;
}

void MainWindow::addRecent(const QString& path) {
  QSettings s;
  QStringList recent = s.value("recentFiles").toStringList();
  recent.removeAll(path);
  recent.prepend(path);
  while (recent.size() > kMaxRecent) recent.removeLast();
  s.setValue("recentFiles", recent);
  rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
  recentMenu_->clear();
  const QStringList recent = QSettings().value("recentFiles").toStringList();
  for (int i = 0; i < recent.size(); ++i) {
    const QString p = recent[i];
    QAction* a = recentMenu_->addAction(QString("&%1 %2").arg(i + 1).arg(p), this, [this, p] {
      if (maybeSave()) openPath(p);
    });
    a->setEnabled(QFileInfo::exists(p));
  }
  recentMenu_->setEnabled(!recent.isEmpty());
}

std::vector<size_t> MainWindow::selectedRows() const {
  std::vector<size_t> rows;
  for (const auto& i : table_->selectionModel()->selectedRows())
    rows.push_back(static_cast<size_t>(i.row()));
  if (rows.empty() && selected_ >= 0) rows.push_back(static_cast<size_t>(selected_));
  std::sort(rows.begin(), rows.end());
  return rows;
}

void MainWindow::excludeSelected(bool exclude) {
  const auto rows = selectedRows();
  if (rows.empty()) return;
  doc_.undoStack()->push(
      new SetExcludedCommand(&doc_, rows, exclude, exclude ? "excluded by the user" : ""));
}

// Keep: the automatic outlier rejection never excludes these samples (undoable; the result,
// computed without them, is cleared until the next solve).
void MainWindow::keepSelected(bool keep) {
  const auto rows = selectedRows();
  if (rows.empty()) return;
  std::vector<session::Sample> samples = doc_.samples();
  for (size_t i : rows)
    if (i < samples.size()) samples[i].keep = keep;
  doc_.undoStack()->push(
      new SetSamplesCommand(&doc_, samples, tr("Keep %1 sample(s)").arg(rows.size())));
}

void MainWindow::removeSelected() {
  const auto rows = selectedRows();
  if (rows.empty()) return;
  std::vector<session::Sample> kept;
  for (size_t i = 0; i < doc_.samples().size(); ++i)
    if (!std::binary_search(rows.begin(), rows.end(), i)) kept.push_back(doc_.samples()[i]);
  doc_.undoStack()->push(
      new SetSamplesCommand(&doc_, kept, tr("Remove %1 sample(s)").arg(rows.size())));
}

void MainWindow::solve() {
  if (job_.isBusy()) return;
  const size_t used = session::poseSamples(doc_.session()).size();
  if (used < 3) {
    reportError(tr("At least 3 used samples are needed to solve (have %1): take or import more "
                   "samples, or include excluded ones (Shift+X)")
                    .arg(used));
    return;
  }
  solveStartIndex_ = doc_.undoStack()->index();
  // The job works on its own copy: the document may be edited while it runs.
  job_.start("solve",
             [s = doc_.session(), dir = doc_.sessionDir(), title = doc_.title().toStdString(),
              selected = selected_](ProgressSink& progress, const StopToken& stop) -> JobOutput {
               auto r = jobs::solveSession(s, s.settings, progress, stop);
               if (!r) return {r.status(), {}};
               auto out = std::make_shared<Solved>();
               out->result = std::move(*r);
               widgets::SnapshotInput in;
               in.session = &s;
               in.sessionDir = dir;
               in.title = title;
               in.result = &out->result;
               in.selectedSample = selected;
               if (stop.stopRequested()) return {Status::cancelled("the solve was cancelled"), {}};
               out->snapshot = std::make_shared<widgets::SceneSnapshot>(widgets::makeSnapshot(in));
               // A Cancel during the views' snapshot still cancels: the session is unchanged.
               if (stop.stopRequested()) return {Status::cancelled("the solve was cancelled"), {}};
               return {Status::ok(), out};
             });
  solver_->setRunning(true);
  progress_->setValue(0);
  progress_->show();
  cancel_->show();
  setMessage(tr("Solving %1 samples…").arg(used));
}

void MainWindow::cancelSolve() {
  if (!job_.isBusy()) return;
  job_.cancel();
  setMessage(tr("Cancelling…"));
}

void MainWindow::onJobFinished(const JobOutput& out) {
  progress_->hide();
  cancel_->hide();
  if (job_.name() == "open")
    onPrepareFinished(out);
  else if (job_.name() == "solve")
    onSolveFinished(out);
}

void MainWindow::onSolveFinished(const JobOutput& out) {
  solver_->setRunning(false);
  if (!out.status) {
    if (out.status.code() == StatusCode::Cancelled)
      setMessage(tr("Solve cancelled: the session is unchanged"));
    else
      reportError(tr("Cannot solve: %1").arg(QString::fromStdString(out.status.message())));
    emit solveFinished(false);
    return;
  }
  auto solved = std::any_cast<std::shared_ptr<Solved>>(out.value);
  const session::CalibrationResult& r = solved->result;
  if (!r.report) {
    const QString why = QString::fromStdString(r.solveError);
    setMessage(why, true);
    result_->setMessage(QString("<p style='color:#b00000'><b>%1</b></p><p>%2</p>")
                            .arg(r.degenerate ? tr("The samples cannot determine the calibration")
                                              : tr("The solve failed"),
                                 why.toHtmlEscaped()));
    emit solveFinished(false);
    return;
  }
  // What the document with this result shows, built in the worker — unless the document
  // was edited while the solve ran, or another method is on display.
  if (doc_.undoStack()->index() == solveStartIndex_ && doc_.displayedMethod() < 0)
    precomputed_ = solved->snapshot;
  doc_.undoStack()->push(new SetResultCommand(&doc_, r));
  refresh();
  const size_t flagged = r.assessment.verdict.flagged.size();
  setMessage(flagged == 0
                 ? tr("Solved: every used sample is within the thresholds")
                 : tr("Solved: %1 sample(s) flagged — see the red and orange entries").arg(flagged),
             false);
  emit solveFinished(true);
}

bool MainWindow::maybeSave() {
  if (!doc_.isModified() || !dialogsEnabled()) return true;
  const auto answer =
      QMessageBox::question(this, tr("Unsaved changes"), tr("Save the changes to this session?"),
                            QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
  if (answer == QMessageBox::Cancel) return false;
  if (answer == QMessageBox::Save) {
    QString p = doc_.filePath();
    if (p.isEmpty())
      p = QFileDialog::getSaveFileName(this, tr("Save session"), "session.json",
                                       tr("Sessions (*.json)"));
    return !p.isEmpty() && saveTo(p);
  }
  removeAutosave();  // discarded
  return true;
}

void MainWindow::closeEvent(QCloseEvent* e) {
  if (!maybeSave()) {
    e->ignore();
    return;
  }
  // A close with nothing unsaved (saved, discarded, or every edit undone): the autosave is
  // stale. With dialogs off and unsaved changes nobody was asked: it stays for recovery.
  if (!doc_.isModified()) removeAutosave();
  showPage(Page::HandEye);  // the saved layout is the hand-eye one, with its docks
  QSettings s;
  s.setValue("window/geometry", saveGeometry());
  s.setValue("window/state", saveState());
  e->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* e) {
  if (e->mimeData()->hasUrls()) e->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* e) {
  QStringList csv, images;
  for (const QUrl& url : e->mimeData()->urls()) {
    const QString p = url.toLocalFile();
    const QFileInfo info(p);
    const QString ext = info.suffix().toLower();
    if (info.isDir() || ext == "json") {
      if (maybeSave()) openPath(p);
      return;
    }
    if (ext == "csv") csv << p;
    if (ext == "png" || ext == "jpg" || ext == "jpeg" || ext == "bmp" || ext == "tif" ||
        ext == "tiff")
      images << p;
  }
  if (csv.size() == 2) {
    // Which is which: the file naming the robot/gripper holds base_from_gripper.
    QString robot = csv[0], camera = csv[1];
    if (QFileInfo(csv[1]).fileName().contains(
            QRegularExpression("robot|gripper|base", QRegularExpression::CaseInsensitiveOption)))
      std::swap(robot, camera);
    importCsv(robot, camera);
  } else if (!csv.isEmpty()) {
    setMessage(tr("Drop the robot and the camera pose CSV files together (two files)"), true);
  }
  if (!images.isEmpty()) {
    // Images are attached, in name order, to the samples that have none yet; they are
    // detected at the next opening (their samples become pending).
    images.sort();
    auto all = doc_.samples();
    int k = 0;
    for (auto& s : all)
      if (s.image.empty() && k < images.size()) {
        s.image = images[k++].toStdString();
        if (s.state != session::SampleState::Excluded && !(s.pose && s.pose->source == "given")) {
          s.state = session::SampleState::Pending;
          s.detection.reset();
          s.pose.reset();
        }
      }
    if (k > 0)
      doc_.undoStack()->push(new SetSamplesCommand(&doc_, all, tr("Attach %1 image(s)").arg(k)));
    if (k < images.size())
      setMessage(tr("%1 image(s) left over: every sample already has one").arg(images.size() - k),
                 true);
  }
  e->acceptProposedAction();
}

}  // namespace hew::gui
