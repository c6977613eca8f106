// MainWindow's imports and exports: the Export dialog (every format of the core exporter), the
// report written with the render thread's figures, and the imports that add samples (pose
// CSV, easy_handeye). The file lifecycle is in MainWindowDocument.cpp.
#include "gui/DocumentCommands.h"
#include "gui/ExportDialog.h"
#include "gui/MainWindow.h"
#include "gui/ReportFigures.h"
#include "jobs/Report.h"
#include "session/EasyHandEye.h"
#include "session/SessionImport.h"
#include "widgets/VtkView.h"

#include <QApplication>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QPointer>

#include <set>

namespace hew::gui {

ExportDialog* MainWindow::openExportDialog() {
  if (doc_.samples().empty()) {
    setMessage(tr("Nothing to export: open or collect a session first"), true);
    return nullptr;
  }
  // One dialog at a time, on the document as it is now.
  if (auto* old = findChild<ExportDialog*>()) old->deleteLater();
  auto* dialog = new ExportDialog(doc_.session(), doc_.filePath(), this);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  connect(dialog, &ExportDialog::exported, this, [this](const QString& summary) {
    setMessage(summary);
    doc_.noteExported(summary);
  });
  dialog->show();
  return dialog;
}

void MainWindow::exportReport() {
  if (!doc_.result()) {
    setMessage(tr("Nothing to report: solve first"), true);
    return;
  }
  const QString dir = QFileDialog::getExistingDirectory(this, tr("Report folder"));
  if (!dir.isEmpty()) writeReport(dir);
}

void MainWindow::writeReport(const QString& dir) {
  // The same files as `report`: the document's result as it is (no re-solve), figures drawn
  // on the render thread like every VTK view, the GUI thread told when it is done.
  auto s = std::make_shared<session::Session>(doc_.session());
  const std::string sessionDir = doc_.sessionDir();
  const std::string label =
      doc_.filePath().isEmpty() ? doc_.title().toStdString() : doc_.filePath().toStdString();
  QPointer<MainWindow> self(this);
  setMessage(tr("Writing the report to %1…").arg(dir));
  widgets::postToRenderThread([s, sessionDir, label, dir = dir.toStdString(), self] {
    cli::FigureRequest req;
    req.session = s.get();
    req.sessionDir = sessionDir;
    req.result = &*s->result;
    req.dir = dir;
    const cli::FigureOutcome figures = writeReportFigures(req);
    jobs::ReportContent content;
    content.sessionLabel = label;
    content.figures = figures.written;
    content.glRenderer = figures.glRenderer;
    content.generatedBy = "the HandEye Workbench GUI";
    const Status st = jobs::writeReport(dir, *s, *s->result, content);
    QMetaObject::invokeMethod(
        qApp,
        [self, st, dir, n = figures.written.size()] {
          if (!self) return;
          if (!st)
            self->reportError(tr("Cannot write the report to %1: %2. Choose another (writable) "
                                 "folder; the session is unchanged.")
                                  .arg(QDir::toNativeSeparators(QString::fromStdString(dir)),
                                       QString::fromStdString(st.message())),
                              tr("Cannot write the report"));
          else
            self->setMessage(
                tr("Report written to %1 (%2 figures)").arg(QString::fromStdString(dir)).arg(n));
          emit self->reportWritten(static_cast<bool>(st));
        },
        Qt::QueuedConnection);
  });
}

void MainWindow::appendSamples(session::Session imported, const QString& what,
                               const QString& from) {
  std::set<std::string> ids;
  for (const auto& s : doc_.samples()) ids.insert(s.id);
  auto all = doc_.samples();
  for (auto& s : imported.samples) {
    if (!ids.insert(s.id).second) {
      reportError(tr("Not imported from %1: sample id %2 is already in the session (ids must "
                     "be unique): rename it in the file or remove the existing sample")
                      .arg(QDir::toNativeSeparators(from), QString::fromStdString(s.id)),
                  tr("Cannot import %1").arg(QFileInfo(from).fileName()));
      return;
    }
    all.push_back(std::move(s));
  }
  doc_.undoStack()->push(new SetSamplesCommand(&doc_, all, what.arg(imported.samples.size())));
}

void MainWindow::importEasyHandEyeDialog() {
  const QString p = QFileDialog::getOpenFileName(this, tr("easy_handeye2 samples"), {},
                                                 tr("easy_handeye2 samples (*.samples *.yaml)"));
  if (p.isEmpty()) return;
  importEasyHandEye(p);
}

void MainWindow::importEasyHandEye(const QString& path) {
  // Into an empty document the file brings its setup and frame names; into a session its
  // samples must be of the session's setup.
  const bool empty = doc_.samples().empty();
  auto imported = session::importEasyHandEyeSamples(
      path.toStdString(),
      empty ? std::nullopt : std::optional<handeye::Setup>(doc_.session().setup));
  if (!imported) {
    // The core's message names the file and line (file:line) and what is wrong there.
    reportError(tr("Cannot import %1: %2. Nothing was imported; fix the file and import it again.")
                    .arg(QDir::toNativeSeparators(path),
                         QString::fromStdString(imported.status().message())),
                tr("Cannot import %1").arg(QFileInfo(path).fileName()));
    return;
  }
  if (!empty) {
    appendSamples(std::move(*imported), tr("Import %1 easy_handeye samples"), path);
    return;
  }
  const QString title = QFileInfo(path).completeBaseName();
  finishOpen(std::move(*imported), QString(), title, QString(), QFileInfo(path).absoluteFilePath());
}

void MainWindow::importCsvDialog() {
  const QString robot = QFileDialog::getOpenFileName(
      this, tr("Robot poses (base_from_gripper) CSV"), QString(), "CSV (*.csv)");
  if (robot.isEmpty()) return;
  const QString camera =
      QFileDialog::getOpenFileName(this, tr("Camera poses (camera_from_target) CSV"),
                                   QFileInfo(robot).absolutePath(), "CSV (*.csv)");
  if (camera.isEmpty()) return;
  importCsv(robot, camera);
}

void MainWindow::importCsv(const QString& robot, const QString& camera) {
  session::CsvImport in;
  in.robotPoses = robot.toStdString();
  in.cameraPoses = camera.toStdString();
  in.setup = doc_.session().setup;
  const std::string where =
      doc_.filePath().isEmpty()
          ? QDir(QFileInfo(robot).absolutePath()).filePath("session.json").toStdString()
          : doc_.filePath().toStdString();
  auto imported = session::importCsv(in, where);
  if (!imported) {
    reportError(tr("Cannot import the pose CSV files: %1. Nothing was imported; fix the file "
                   "and import it again.")
                    .arg(QString::fromStdString(imported.status().message())),
                tr("Cannot import %1").arg(QFileInfo(camera).fileName()));
    return;
  }
  appendSamples(std::move(*imported), tr("Import %1 samples"), camera);
}

}  // namespace hew::gui
