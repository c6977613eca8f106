#include "gui/MainWindow.h"

#include "cli/HandEyeJson.h"
#include "gui/CoreSession.h"
#include "gui/DocumentCommands.h"
#include "gui/GuidedPanel.h"
#include "gui/HeadlessReport.h"
#include "gui/LivePanel.h"
#include "gui/ResultPanel.h"
#include "gui/SampleTableModel.h"
#include "gui/SolverPanel.h"
#include "widgets/ImageView.h"
#include "widgets/PlotView.h"
#include "widgets/SceneView.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QCryptographicHash>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QDragEnterEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QSaveFile>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableView>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrent>

#include "session/SessionJson.h"

#include <sstream>

namespace hew::gui {

namespace {
bool dialogsEnabled() { return qEnvironmentVariableIntValue("HEW_NO_DIALOGS") == 0; }
constexpr int kMaxRecent = 8;
}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setObjectName("mainWindow");
  setWindowIcon(QIcon(":/hew/handeye-workbench.svg"));
  setAcceptDrops(true);
  setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks | QMainWindow::AllowNestedDocks);
  scene_ = new widgets::SceneView;
  setCentralWidget(scene_);
  buildDocks();
  buildMenus();

  progress_ = new QProgressBar;
  progress_->setObjectName("progress");
  progress_->setMaximumWidth(220);
  progress_->setRange(0, 100);
  progress_->hide();
  cancel_ = new QPushButton(tr("Cancel"));
  cancel_->setObjectName("statusCancel");
  cancel_->hide();
  status_ = new QLabel;
  status_->setObjectName("statusText");
  statusBar()->addWidget(status_, 1);
  statusBar()->addPermanentWidget(progress_);
  statusBar()->addPermanentWidget(cancel_);
  connect(cancel_, &QPushButton::clicked, this, [this] {
    if (prepareStop_) prepareStop_->requestStop();
    cancelSolve();
  });

  connect(&doc_, &WorkbenchDocument::changed, this, &MainWindow::scheduleRefresh);
  connect(&doc_, &WorkbenchDocument::modifiedChanged, this, &MainWindow::updateTitle);
  connect(&doc_, &WorkbenchDocument::fileChanged, this, &MainWindow::updateTitle);
  connect(&job_, &SolveJob::progress, this, [this](int v, const QString& m) {
    progress_->setValue(v);
    status_->setText(m);
  });
  connect(&job_, &SolveJob::finished, this, &MainWindow::onSolveFinished);
  connect(scene_, &widgets::SceneView::samplePicked, this, &MainWindow::selectSample);

  autosave_.setInterval(30000);
  connect(&autosave_, &QTimer::timeout, this, [this] {
    if (doc_.isModified()) writeAutosave();
  });
  autosave_.start();

  QSettings settings;
  resize(1400, 900);
  defaultState_ = saveState();
  restoreGeometry(settings.value("window/geometry").toByteArray());
  restoreState(settings.value("window/state").toByteArray());
  rebuildRecentMenu();
  updateTitle();
  refresh();
}

MainWindow::~MainWindow() {
  if (job_.isRunning()) {
    job_.cancel();
    job_.waitForFinished();
  }
}

void MainWindow::buildDocks() {
  auto dock = [this](const QString& title, const QString& name, QWidget* w, Qt::DockWidgetArea area) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(name);  // the key of its saved state
    d->setWidget(w);
    addDockWidget(area, d);
    return d;
  };
  // Samples
  auto* samples = new QWidget;
  auto* sl = new QVBoxLayout(samples);
  sl->setContentsMargins(2, 2, 2, 2);
  table_ = new QTableView;
  table_->setObjectName("sampleTable");
  model_ = new SampleTableModel(this);
  table_->setModel(model_);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  table_->verticalHeader()->hide();
  table_->verticalHeader()->setDefaultSectionSize(20);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->setAlternatingRowColors(true);
  sl->addWidget(table_);
  connect(model_, &SampleTableModel::includeToggled, this, [this](int row, bool include) {
    doc_.undoStack()->push(new SetExcludedCommand(&doc_, {static_cast<size_t>(row)}, !include,
                                                  include ? std::string() : "excluded by the user"));
  });
  connect(table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
          [this](const QModelIndex& current) {
            if (!selecting_ && current.isValid()) selectSample(current.row());
          });
  auto* samplesDock = dock(tr("Samples"), "dock_samples", samples, Qt::LeftDockWidgetArea);

  // Image
  auto* imageBox = new QWidget;
  auto* il = new QVBoxLayout(imageBox);
  il->setContentsMargins(2, 2, 2, 2);
  image_ = new widgets::ImageView;
  il->addWidget(image_, 1);
  auto* magRow = new QHBoxLayout;
  magRow->addWidget(new QLabel(tr("Residual magnification")));
  magnification_ = new QDoubleSpinBox;
  magnification_->setRange(1, 500);
  magnification_->setValue(20);
  magnification_->setPrefix("×");
  magRow->addWidget(magnification_);
  magRow->addStretch(1);
  il->addLayout(magRow);
  connect(magnification_, &QDoubleSpinBox::valueChanged, image_, &widgets::ImageView::setMagnification);
  auto* imageDock = dock(tr("Image"), "dock_image", imageBox, Qt::RightDockWidgetArea);

  // Plots
  plotTabs_ = new QTabWidget;
  plotTabs_->setObjectName("plotTabs");
  const std::pair<widgets::PlotKind, QString> kinds[] = {
      {widgets::PlotKind::SampleResiduals, tr("Residuals")},
      {widgets::PlotKind::InvariantMismatch, tr("Screw invariants")},
      {widgets::PlotKind::SolverComparison, tr("Solvers")},
      {widgets::PlotKind::Reprojection, tr("Reprojection")}};
  for (const auto& [kind, name] : kinds) {
    auto* p = new widgets::PlotView(kind);
    plots_.push_back(p);
    plotTabs_->addTab(p, name);
  }
  auto* plotDock = dock(tr("Plots"), "dock_plots", plotTabs_, Qt::BottomDockWidgetArea);

  solver_ = new SolverPanel;
  auto* solverDock = dock(tr("Solver"), "dock_solver", solver_, Qt::RightDockWidgetArea);
  connect(solver_, &SolverPanel::settingsEdited, this, [this](const SolverSettings& s, const QString& what) {
    doc_.undoStack()->push(new SetSettingsCommand(&doc_, s, what));
  });
  connect(solver_, &SolverPanel::solveRequested, this, &MainWindow::solve);
  connect(solver_, &SolverPanel::cancelRequested, this, &MainWindow::cancelSolve);
  connect(solver_, &SolverPanel::methodChosen, this, [this](int i) { doc_.setDisplayedMethod(i); });

  result_ = new ResultPanel;
  auto* resultDock = dock(tr("Result"), "dock_result", result_, Qt::RightDockWidgetArea);
  connect(result_, &ResultPanel::exportRequested, this, &MainWindow::exportResult);

  guided_ = new GuidedPanel;
  auto* guidedDock = dock(tr("Guided calibration"), "dock_guided", guided_, Qt::LeftDockWidgetArea);
  connect(guided_, &GuidedPanel::retakeSampleActivated, this, &MainWindow::selectSample);
  connect(guided_, &GuidedPanel::limitsChanged, this, &MainWindow::scheduleRefresh);

  live_ = new LivePanel(&doc_);
  auto* liveDock = dock(tr("Live acquisition"), "dock_live", live_, Qt::RightDockWidgetArea);
  connect(live_, &LivePanel::statusMessage, this, [this](const QString& t, bool error) { setMessage(t, error); });
  connect(live_, &LivePanel::sessionCreated, this, [this](const QString& file) { addRecent(file); });
  connect(live_, &LivePanel::sampleRecorded, this, [this] {
    selectSample(static_cast<int>(doc_.samples().size()) - 1);
  });
  auto* takeShortcut = new QAction(tr("Take Sample"), this);
  takeShortcut->setShortcut(QKeySequence(Qt::Key_F9));
  takeShortcut->setShortcutContext(Qt::ApplicationShortcut);
  connect(takeShortcut, &QAction::triggered, live_, &LivePanel::takeSample);
  addAction(takeShortcut);
  tabifyDockWidget(imageDock, liveDock);
  imageDock->raise();

  tabifyDockWidget(solverDock, resultDock);
  solverDock->raise();
  tabifyDockWidget(samplesDock, guidedDock);
  samplesDock->raise();
  resizeDocks({samplesDock, imageDock}, {430, 460}, Qt::Horizontal);
  resizeDocks({plotDock}, {300}, Qt::Vertical);
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&New"), QKeySequence::New, this, [this] {
    if (!maybeSave()) return;
    doc_.clear();
    selected_ = -1;
  });
  file->addAction(tr("&Open…"), QKeySequence::Open, this, [this] {
    if (!maybeSave()) return;
    const QString p = QFileDialog::getOpenFileName(this, tr("Open session"), QString(),
                                                   tr("Workbench documents (*.hew.json *.json);;All files (*)"));
    if (!p.isEmpty()) openPath(p);
  });
  file->addAction(tr("Open &Folder…"), QKeySequence(tr("Ctrl+Shift+O")), this, [this] {
    if (!maybeSave()) return;
    const QString p = QFileDialog::getExistingDirectory(this, tr("Folder with robot_poses.csv and camera_poses.csv"));
    if (!p.isEmpty()) openPath(p);
  });
  recentMenu_ = file->addMenu(tr("Open &Recent"));
  file->addAction(tr("&Import Pose CSV…"), QKeySequence(tr("Ctrl+I")), this, &MainWindow::importCsvDialog);
  file->addSeparator();
  file->addAction(tr("&Save"), QKeySequence::Save, this, [this] {
    if (doc_.filePath().isEmpty()) {
      const QString p = QFileDialog::getSaveFileName(this, tr("Save session"), doc_.title() + ".hew.json",
                                                     tr("Workbench documents (*.hew.json)"));
      if (!p.isEmpty()) saveTo(p);
    } else {
      saveTo(doc_.filePath());
    }
  });
  file->addAction(tr("Save &As…"), QKeySequence::SaveAs, this, [this] {
    const QString p = QFileDialog::getSaveFileName(this, tr("Save session"), doc_.title() + ".hew.json",
                                                   tr("Workbench documents (*.hew.json)"));
    if (!p.isEmpty()) saveTo(p);
  });
  file->addAction(tr("Recover &Autosave"), this, [this] { recoverAutosave(); });
  file->addSeparator();
  file->addAction(tr("&Export Result JSON…"), QKeySequence(tr("Ctrl+E")), this, &MainWindow::exportResult);
  file->addAction(tr("Export &Report…"), QKeySequence(tr("Ctrl+Shift+E")), this, &MainWindow::exportReport);
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = doc_.undoStack()->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = doc_.undoStack()->createRedoAction(this, tr("&Redo"));
  redo->setShortcut(QKeySequence::Redo);
  edit->addAction(undo);
  edit->addAction(redo);
  edit->addSeparator();
  edit->addAction(tr("E&xclude Selected Samples"), QKeySequence(tr("X")), this, [this] { excludeSelected(true); });
  edit->addAction(tr("I&nclude Selected Samples"), QKeySequence(tr("Shift+X")), this, [this] { excludeSelected(false); });
  edit->addAction(tr("&Remove Selected Samples"), QKeySequence::Delete, this, &MainWindow::removeSelected);
  edit->addAction(tr("Select &Next Sample"), QKeySequence(tr("J")), this, [this] {
    if (!snapshot_->samples.empty()) selectSample((selected_ + 1) % static_cast<int>(snapshot_->samples.size()));
  });
  edit->addAction(tr("Select &Previous Sample"), QKeySequence(tr("K")), this, [this] {
    const int n = static_cast<int>(snapshot_->samples.size());
    if (n > 0) selectSample((selected_ - 1 + n) % n);
  });

  viewMenu_ = menuBar()->addMenu(tr("&View"));
  for (auto* d : findChildren<QDockWidget*>()) viewMenu_->addAction(d->toggleViewAction());
  viewMenu_->addSeparator();
  viewMenu_->addAction(tr("Reset &Camera"), QKeySequence(tr("Ctrl+R")), this, [this] { scene_->resetCamera(); });
  viewMenu_->addAction(tr("Reset &Layout"), this, [this] { restoreState(defaultState_); });

  QMenu* calib = menuBar()->addMenu(tr("&Calibrate"));
  calib->addAction(tr("&Solve"), QKeySequence(tr("F5")), this, &MainWindow::solve);
  calib->addAction(tr("&Cancel"), QKeySequence(tr("Esc")), this, &MainWindow::cancelSolve);

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&Guided Calibration"), QKeySequence::HelpContents, this, [this] {
    if (auto* d = findChild<QDockWidget*>("dock_guided")) {
      d->show();
      d->raise();
    }
  });
  help->addAction(tr("&About HandEye Workbench"), this, [this] {
    QMessageBox::about(this, tr("About HandEye Workbench"),
                       tr("<b>HandEye Workbench 0.1.0</b><p>Hand-eye and robot-world calibration after F. Dornaika's "
                          "1995 thesis: AX = XB solvers, screw-invariant diagnostics, uncertainty.</p>"
                          "<p>Rendering: VTK %1 on Qt %2, software OpenGL (Mesa llvmpipe).</p>")
                           .arg("9.1").arg(qVersion()));
  });
}

void MainWindow::scheduleRefresh() {
  // Coalesce: several document signals from one command give one refresh, after the
  // command returns (no view re-reads a half-applied edit).
  if (refreshTimer_ == nullptr) {
    refreshTimer_ = new QTimer(this);
    refreshTimer_->setSingleShot(true);
    refreshTimer_->setInterval(0);
    connect(refreshTimer_, &QTimer::timeout, this, &MainWindow::refresh);
  }
  if (!refreshTimer_->isActive()) refreshTimer_->start();
}

void MainWindow::refresh() {
  if (refreshTimer_ != nullptr) refreshTimer_->stop();  // this refresh serves a pending one
  if (selected_ >= static_cast<int>(doc_.samples().size())) selected_ = -1;
  std::shared_ptr<widgets::SceneSnapshot> next = std::move(precomputed_);
  if (!next) next = std::make_shared<widgets::SceneSnapshot>(doc_.snapshot(selected_));
  next->selectedSample = selected_;
  snapshot_ = std::move(next);
  model_->setSnapshot(snapshot_);
  scene_->setSnapshot(snapshot_);
  for (auto* p : plots_) p->setSnapshot(snapshot_);
  solver_->setFrom(doc_);
  result_->setFrom(doc_);
  guided_->setFrom(doc_, snapshot_);
  if (live_->isVisible()) live_->documentChanged();
  const widgets::SampleView* s = selected_ >= 0 ? &snapshot_->samples[static_cast<size_t>(selected_)] : nullptr;
  image_->setSample(s, snapshot_->camera, 1.0);
  updateTitle();
  emit refreshed();
}

void MainWindow::selectSample(int index) {
  if (index < -1 || index >= static_cast<int>(snapshot_->samples.size())) return;
  selected_ = index;
  // Linked selection: list, 3D view, plots, image (the guard stops the list echoing back).
  selecting_ = true;
  if (index >= 0) {
    const QModelIndex mi = model_->index(index, SampleTableModel::Id);
    if (table_->currentIndex().row() != index) table_->setCurrentIndex(mi);
    table_->scrollTo(mi);
  }
  selecting_ = false;
  scene_->setSelectedSample(index);
  for (auto* p : plots_) p->setSelectedSample(index);
  image_->setSample(index >= 0 ? &snapshot_->samples[static_cast<size_t>(index)] : nullptr, snapshot_->camera, 1.0);
  if (index >= 0) {
    const auto& s = snapshot_->samples[static_cast<size_t>(index)];
    setMessage(QString("%1: %2%3").arg(QString::fromStdString(s.id), widgets::sampleStateName(s.state),
                                       s.reason.empty() ? QString() : " — " + QString::fromStdString(s.reason)));
  }
}

void MainWindow::updateTitle() {
  const QString name = doc_.filePath().isEmpty() ? (doc_.title().isEmpty() ? tr("untitled") : doc_.title())
                                                 : QFileInfo(doc_.filePath()).fileName();
  setWindowTitle(QString("%1[*] — HandEye Workbench").arg(name));
  setWindowModified(doc_.isModified());
}

void MainWindow::setMessage(const QString& text, bool error) {
  lastMessage_ = text;
  status_->setText(text);
  status_->setStyleSheet(error ? "color: #b00000; font-weight: bold" : "");
}

bool MainWindow::openPath(const QString& path) {
  if (job_.isRunning()) {
    job_.cancel();
    job_.waitForFinished();
  }
  QString sessionFile;
  if (isCoreSessionPath(path, &sessionFile)) return openCoreSession(sessionFile);
  if (Status st = doc_.load(path); !st) {
    setMessage(tr("Cannot open %1: %2").arg(path, QString::fromStdString(st.message())), true);
    if (dialogsEnabled()) QMessageBox::warning(this, tr("Cannot open"), QString::fromStdString(st.message()));
    return false;
  }
  selected_ = -1;
  addRecent(QFileInfo(path).absoluteFilePath());
  setMessage(tr("Opened %1 (%2 samples)").arg(path).arg(doc_.samples().size()));
  const QFileInfo autosave(autosavePath());
  if (autosave.exists() && autosave.lastModified() > QFileInfo(path).lastModified() && dialogsEnabled()) {
    if (QMessageBox::question(this, tr("Recover unsaved changes?"),
                              tr("An autosave of this session is newer than the file (the workbench may have "
                                 "stopped before saving). Recover it?")) == QMessageBox::Yes)
      recoverAutosave();
  }
  refresh();
  scene_->resetCamera();
  return true;
}

bool MainWindow::openCoreSession(const QString& sessionFile) {
  auto loaded = session::loadSession(sessionFile.toStdString());
  if (!loaded) {
    setMessage(tr("Cannot open %1: %2").arg(sessionFile, QString::fromStdString(loaded.status().message())), true);
    if (dialogsEnabled()) QMessageBox::warning(this, tr("Cannot open"), QString::fromStdString(loaded.status().message()));
    emit sessionOpened(false);
    return false;
  }
  auto finish = [this, sessionFile](session::Session s, const QString& summary) {
    if (Status st = doc_.loadCoreSession(std::move(s), sessionFile); !st) {
      setMessage(tr("Cannot open %1: %2").arg(sessionFile, QString::fromStdString(st.message())), true);
      emit sessionOpened(false);
      return;
    }
    selected_ = -1;
    addRecent(sessionFile);
    setMessage(tr("Opened %1 (%2 samples)%3").arg(sessionFile).arg(doc_.samples().size()).arg(
        summary.isEmpty() ? QString() : " — " + summary.section('\n', 0, 0)));
    refresh();
    scene_->resetCamera();
    emit sessionOpened(true);
  };
  if (!needsPreparation(*loaded)) {
    finish(std::move(*loaded), {});
    return true;
  }
  // Detection, intrinsics and poses take seconds: a worker, with progress and cancel; the
  // current document stays until the prepared session replaces it.
  if (prepareWatcher_ && prepareWatcher_->isRunning()) return false;
  struct Outcome {
    Status status;
    session::Session session;
    QString summary;
  };
  auto stop = std::make_shared<StopSource>();
  prepareStop_ = stop;
  const std::string file = sessionFile.toStdString();
  auto future = QtConcurrent::run([file, stop, s = std::move(*loaded)](QPromise<std::shared_ptr<Outcome>>& promise) mutable {
    struct Sink : ProgressSink {
      QPromise<std::shared_ptr<Outcome>>* p;
      void report(double f, const std::string& m) override {
        p->setProgressValueAndText(static_cast<int>(f * 100), QString::fromStdString(m));
      }
    } sink;
    sink.p = &promise;
    promise.setProgressRange(0, 100);
    auto out = std::make_shared<Outcome>();
    std::string summary;
    out->status = prepareCoreSession(s, file, sink, stop->token(), &summary);
    out->session = std::move(s);
    out->summary = QString::fromStdString(summary);
    promise.addResult(out);
  });
  prepareWatcher_ = std::make_unique<QFutureWatcher<std::shared_ptr<Outcome>>>();
  auto* watcher = static_cast<QFutureWatcher<std::shared_ptr<Outcome>>*>(prepareWatcher_.get());
  connect(watcher, &QFutureWatcherBase::progressValueChanged, progress_, &QProgressBar::setValue);
  connect(watcher, &QFutureWatcherBase::progressTextChanged, this, [this](const QString& t) { setMessage(t); });
  connect(watcher, &QFutureWatcherBase::finished, this, [this, watcher, finish, sessionFile] {
    progress_->hide();
    cancel_->hide();
    prepareStop_.reset();
    if (watcher->future().resultCount() == 0) {
      emit sessionOpened(false);
      return;
    }
    auto out = watcher->future().result();
    if (!out->status) {
      const QString why = QString::fromStdString(out->status.message());
      setMessage(out->status.code() == StatusCode::Cancelled ? tr("Opening cancelled: the current session is unchanged")
                                                              : tr("Cannot prepare %1: %2").arg(sessionFile, why),
                 out->status.code() != StatusCode::Cancelled);
      if (out->status.code() != StatusCode::Cancelled && dialogsEnabled())
        QMessageBox::warning(this, tr("Cannot open"), why);
      emit sessionOpened(false);
      return;
    }
    finish(std::move(out->session), out->summary);
  });
  watcher->setFuture(future);
  progress_->setValue(0);
  progress_->show();
  cancel_->show();
  setMessage(tr("Detecting the target in %1…").arg(sessionFile));
  return true;
}

bool MainWindow::saveTo(const QString& path) {
  if (Status st = doc_.save(path); !st) {
    setMessage(QString::fromStdString(st.message()), true);
    if (dialogsEnabled()) QMessageBox::warning(this, tr("Cannot save"), QString::fromStdString(st.message()));
    return false;
  }
  QFile::remove(autosavePath());
  addRecent(doc_.filePath());
  setMessage(tr("Saved %1").arg(path));
  updateTitle();
  return true;
}

QString MainWindow::autosavePath() const {
  const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/autosave";
  const QString key = doc_.filePath().isEmpty() ? QString("untitled-") + doc_.title() : doc_.filePath();
  const QString hash = QCryptographicHash::hash(key.toUtf8(), QCryptographicHash::Sha1).toHex().left(12);
  return dir + "/" + hash + ".hew.json";
}

bool MainWindow::writeAutosave() {
  const QString p = autosavePath();
  QDir().mkpath(QFileInfo(p).absolutePath());
  QSaveFile f(p);
  if (!f.open(QIODevice::WriteOnly)) return false;
  f.write(doc_.toJson());
  return f.commit();
}

bool MainWindow::recoverAutosave() {
  QFile f(autosavePath());
  if (!f.open(QIODevice::ReadOnly)) {
    setMessage(tr("No autosave for this session"), true);
    return false;
  }
  // The recovered state goes on the undo stack as one edit, so it can be undone and saved.
  WorkbenchDocument recovered;
  if (Status st = recovered.fromJson(f.readAll(), QFileInfo(doc_.filePath()).absolutePath()); !st) {
    setMessage(tr("The autosave cannot be read: %1").arg(QString::fromStdString(st.message())), true);
    return false;
  }
  doc_.undoStack()->push(new SetSamplesCommand(&doc_, recovered.samples(), tr("Recover autosave")));
  if (!(recovered.settings() == doc_.settings()))
    doc_.undoStack()->push(new SetSettingsCommand(&doc_, recovered.settings(), tr("Recover autosave settings")));
  setMessage(tr("Recovered the autosave"));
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
  for (const auto& i : table_->selectionModel()->selectedRows()) rows.push_back(static_cast<size_t>(i.row()));
  if (rows.empty() && selected_ >= 0) rows.push_back(static_cast<size_t>(selected_));
  std::sort(rows.begin(), rows.end());
  return rows;
}

void MainWindow::excludeSelected(bool exclude) {
  const auto rows = selectedRows();
  if (rows.empty()) return;
  doc_.undoStack()->push(new SetExcludedCommand(&doc_, rows, exclude, exclude ? "excluded by the user" : ""));
}

void MainWindow::removeSelected() {
  const auto rows = selectedRows();
  if (rows.empty()) return;
  std::vector<widgets::SampleInput> kept;
  for (size_t i = 0; i < doc_.samples().size(); ++i)
    if (!std::binary_search(rows.begin(), rows.end(), i)) kept.push_back(doc_.samples()[i]);
  doc_.undoStack()->push(new SetSamplesCommand(&doc_, kept, tr("Remove %1 sample(s)").arg(rows.size())));
}

void MainWindow::solve() {
  if (job_.isRunning()) return;
  const auto used = widgets::usedSamples(doc_.samples());
  if (used.size() < 3) {
    setMessage(tr("At least 3 used samples are needed to solve (have %1)").arg(used.size()), true);
    return;
  }
  solveStartIndex_ = doc_.undoStack()->index();
  job_.start(used, doc_.settings().toOptions(), doc_.snapshotInput(selected_));
  solver_->setRunning(true);
  progress_->setValue(0);
  progress_->show();
  cancel_->show();
  setMessage(tr("Solving %1 samples…").arg(used.size()));
}

void MainWindow::cancelSolve() {
  if (!job_.isRunning()) return;
  job_.cancel();
  setMessage(tr("Cancelling…"));
}

void MainWindow::onSolveFinished(const SolveOutcome& o) {
  solver_->setRunning(false);
  progress_->hide();
  cancel_->hide();
  if (o.cancelled) {
    setMessage(tr("Solve cancelled: the session is unchanged"));
    emit solveFinished(false);
    return;
  }
  if (!o.ok) {
    setMessage(o.error, true);
    result_->setMessage(QString("<p style='color:#b00000'><b>%1</b></p><p>%2</p>")
                            .arg(o.degenerate ? tr("The samples cannot determine the calibration")
                                              : tr("The solve failed"),
                                 o.error.toHtmlEscaped()));
    emit solveFinished(false);
    return;
  }
  // What the document with this result shows, built in the worker — unless the document
  // was edited while the solve ran.
  if (doc_.undoStack()->index() == solveStartIndex_) precomputed_ = o.snapshot;
  doc_.undoStack()->push(new SetResultCommand(&doc_, o.report));
  size_t flagged = 0;
  refresh();
  for (const auto& s : snapshot_->samples)
    flagged += s.state == widgets::SampleState::OverThreshold || s.state == widgets::SampleState::Inconsistent;
  setMessage(flagged == 0 ? tr("Solved: every used sample is within the thresholds")
                          : tr("Solved: %1 sample(s) flagged — see the red and orange entries").arg(flagged),
             false);
  emit solveFinished(true);
}

void MainWindow::exportResult() {
  if (!doc_.report()) {
    setMessage(tr("Nothing to export: solve first"), true);
    return;
  }
  const QString p = QFileDialog::getSaveFileName(this, tr("Export result"), "result.json", tr("JSON (*.json)"));
  if (p.isEmpty()) return;
  std::string why;
  if (!cli::writeJsonFile(p.toStdString(), cli::handEyeReportToJson(*doc_.report(), doc_.settings().toOptions()), &why))
    setMessage(QString::fromStdString(why), true);
  else
    setMessage(tr("Exported %1").arg(p));
}

void MainWindow::exportReport() {
  if (doc_.filePath().isEmpty() && doc_.samples().empty()) return;
  const QString dir = QFileDialog::getExistingDirectory(this, tr("Report folder"));
  if (dir.isEmpty()) return;
  // The report renders with the same code as --headless, from the saved state.
  const QString tmp = QDir(dir).filePath("session.hew.json");
  QSaveFile f(tmp);
  if (!f.open(QIODevice::WriteOnly)) return;
  f.write(doc_.toJson());
  if (!f.commit()) return;
  HeadlessOptions o;
  o.session = tmp;
  o.reportDir = dir;
  std::ostringstream out, err;
  runHeadless(o, out, err);
  setMessage(tr("Report written to %1").arg(dir));
}

void MainWindow::importCsvDialog() {
  const QString robot = QFileDialog::getOpenFileName(this, tr("Robot poses (base_from_gripper) CSV"), QString(), "CSV (*.csv)");
  if (robot.isEmpty()) return;
  const QString camera = QFileDialog::getOpenFileName(this, tr("Camera poses (camera_from_target) CSV"),
                                                      QFileInfo(robot).absolutePath(), "CSV (*.csv)");
  if (camera.isEmpty()) return;
  std::vector<widgets::SampleInput> imported;
  if (Status st = doc_.importCsv(robot, camera, &imported); !st) {
    setMessage(QString::fromStdString(st.message()), true);
    return;
  }
  auto all = doc_.samples();
  for (auto& s : imported) all.push_back(std::move(s));
  doc_.undoStack()->push(new SetSamplesCommand(&doc_, all, tr("Import %1 samples").arg(imported.size())));
}

bool MainWindow::maybeSave() {
  if (!doc_.isModified() || !dialogsEnabled()) return true;
  const auto answer = QMessageBox::question(this, tr("Unsaved changes"), tr("Save the changes to this session?"),
                                            QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
  if (answer == QMessageBox::Cancel) return false;
  if (answer == QMessageBox::Save) {
    QString p = doc_.filePath();
    if (p.isEmpty()) p = QFileDialog::getSaveFileName(this, tr("Save session"), doc_.title() + ".hew.json");
    return !p.isEmpty() && saveTo(p);
  }
  QFile::remove(autosavePath());
  return true;
}

void MainWindow::closeEvent(QCloseEvent* e) {
  if (!maybeSave()) {
    e->ignore();
    return;
  }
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
    if (ext == "png" || ext == "jpg" || ext == "jpeg" || ext == "bmp" || ext == "tif" || ext == "tiff") images << p;
  }
  if (csv.size() == 2) {
    // Which is which: the file naming the robot/gripper holds base_from_gripper.
    QString robot = csv[0], camera = csv[1];
    if (QFileInfo(csv[1]).fileName().contains(QRegularExpression("robot|gripper|base", QRegularExpression::CaseInsensitiveOption)))
      std::swap(robot, camera);
    std::vector<widgets::SampleInput> imported;
    if (Status st = doc_.importCsv(robot, camera, &imported); !st) {
      setMessage(QString::fromStdString(st.message()), true);
      return;
    }
    auto all = doc_.samples();
    for (auto& s : imported) all.push_back(std::move(s));
    doc_.undoStack()->push(new SetSamplesCommand(&doc_, all, tr("Import %1 samples").arg(imported.size())));
  } else if (!csv.isEmpty()) {
    setMessage(tr("Drop the robot and the camera pose CSV files together (two files)"), true);
  }
  if (!images.isEmpty()) {
    // Images are attached, in name order, to the samples that have none yet.
    images.sort();
    auto all = doc_.samples();
    int k = 0;
    for (auto& s : all)
      if (s.imagePath.empty() && k < images.size()) s.imagePath = images[k++].toStdString();
    if (k > 0) doc_.undoStack()->push(new SetSamplesCommand(&doc_, all, tr("Attach %1 image(s)").arg(k)));
    if (k < images.size()) setMessage(tr("%1 image(s) left over: every sample already has one").arg(images.size() - k), true);
  }
  e->acceptProposedAction();
}

}  // namespace hew::gui
