#include "gui/MainWindow.h"

#include "gui/DocumentCommands.h"
#include "gui/GuiMain.h"
#include "gui/GuidedPanel.h"
#include "gui/IntrinsicsPanel.h"
#include "gui/LivePanel.h"
#include "gui/ResultPanel.h"
#include "gui/SampleTable.h"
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
#include <QFrame>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QSaveFile>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableView>
#include <QVBoxLayout>

#include <algorithm>

namespace hew::gui {

bool dialogsEnabled() { return qEnvironmentVariableIntValue("HEW_NO_DIALOGS") == 0; }

QString sessionSettingKey(const char* kind, const QString& sessionFile) {
  return QString::fromLatin1(kind) + "/" + QFileInfo(sessionFile).absoluteFilePath();
}

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setObjectName("mainWindow");
  hewInitWorkbenchResources();
  setWindowIcon(QIcon(":/hew/handeye-workbench.svg"));
  setAcceptDrops(true);
  setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks |
                 QMainWindow::AllowNestedDocks);
  scene_ = new widgets::SceneView;
  buildPages();  // the central stack: the 3D view, then the pages
  buildDocks();
  buildMenus();

  progress_ = new QProgressBar;
  progress_->setObjectName("progress");
  progress_->setMaximumWidth(220);
  progress_->setRange(0, 100);
  progress_->hide();
  cancel_ = new QPushButton(tr("Cancel"));
  cancel_->setObjectName("statusCancel");
  cancel_->setToolTip(tr("Stop the running job (Esc); nothing it did is kept"));
  cancel_->hide();
  status_ = new QLabel;
  status_->setObjectName("statusText");
  statusBar()->addWidget(status_, 1);
  statusBar()->addPermanentWidget(progress_);
  statusBar()->addPermanentWidget(cancel_);
  connect(cancel_, &QPushButton::clicked, this, &MainWindow::cancelSolve);

  connect(&doc_, &SessionDocument::changed, this, &MainWindow::scheduleRefresh);
  connect(&doc_, &SessionDocument::modifiedChanged, this, &MainWindow::updateTitle);
  connect(&doc_, &SessionDocument::fileChanged, this, &MainWindow::updateTitle);
  connect(&job_, &JobRunner::progress, this, [this](int v, const QString& m) {
    progress_->setValue(v);
    status_->setText(m);
  });
  connect(&job_, &JobRunner::finished, this, &MainWindow::onJobFinished);
  connect(scene_, &widgets::SceneView::samplePicked, this, &MainWindow::selectSample);
  // The 3D camera is remembered per session file in the settings, as the selection is (not in
  // the file: looking around is no edit of the session).
  connect(scene_, &widgets::SceneView::cameraMoved, this,
          [](const QString& owner, const widgets::SceneCamera& c) {
            if (owner.isEmpty()) return;
            QVariantList numbers;
            for (double v : c.toNumbers()) numbers << v;
            QSettings().setValue(sessionSettingKey("camera", owner), numbers);
          });
  connect(&doc_, &SessionDocument::fileChanged, scene_, &widgets::SceneView::setCameraOwner);
  connect(&doc_, &SessionDocument::saved, scene_, &widgets::SceneView::reportCamera);
  connect(this, &MainWindow::sessionOpened, this, &MainWindow::restoreCamera);

  autosave_.setInterval(30000);
  connect(&autosave_, &QTimer::timeout, this, &MainWindow::onAutosaveTimer);
  autosave_.start();

  QSettings settings;
  // 1400×900, or the screen's available area when it is smaller (a 1366×768 laptop).
  const QSize screen =
      this->screen() ? this->screen()->availableGeometry().size() : QSize(1400, 900);
  resize(std::min(1400, screen.width()), std::min(900, screen.height()));
  defaultState_ = saveState();
  restoreGeometry(settings.value("window/geometry").toByteArray());
  docksFitted_ = restoreState(settings.value("window/state").toByteArray());
  rebuildRecentMenu();
  updateTitle();
  refresh();
}

// The right column as wide as the solver's form and, when the window is tall enough, the form
// whole (Solve in view) under the image; the plots keep about a third of the height.
void MainWindow::fitDocksToWindow() {
  auto* samples = findChild<QDockWidget*>("dock_samples");
  auto* image = findChild<QDockWidget*>("dock_image");
  auto* solver = findChild<QDockWidget*>("dock_solver");
  auto* plots = findChild<QDockWidget*>("dock_plots");
  if (!samples || !image || !solver || !plots) return;
  const QSize form = solver_->sizeHint();
  // The 3D view stays the largest single view: the samples column takes a fifth of the width
  // (220–300 px), the plots a quarter of the height (at least 190 px: their two charts then
  // sit side by side, PlotView::wideLayout).
  const int samplesWidth = std::clamp(width() / 5, 220, 300);
  resizeDocks({samples, image}, {samplesWidth, form.width() + 24}, Qt::Horizontal);
  const int plotHeight = std::max(190, height() / 4);
  const int column = height() - plotHeight - 80;  // menu, page bar, status bar
  const int solverHeight = std::min(form.height() + 40, std::max(200, column - 160));
  resizeDocks({image, solver}, {std::max(160, column - solverHeight), solverHeight}, Qt::Vertical);
  resizeDocks({plots}, {plotHeight}, Qt::Vertical);
}

void MainWindow::showEvent(QShowEvent* e) {
  QMainWindow::showEvent(e);
  if (docksFitted_) return;
  docksFitted_ = true;
  // Once the window has its size and its layout: resizeDocks() before that is not kept.
  QTimer::singleShot(0, this, &MainWindow::fitDocksToWindow);
}

// A running job is asked to stop by the JobRunner's destructor; it owns its data and ends
// on its own (the window does not wait for it).
MainWindow::~MainWindow() = default;

void MainWindow::buildDocks() {
  // Form-like panels sit in a scroll area: their full height (the live panel's controls, the
  // solver's form and table) would otherwise set the window's minimum height above a
  // 1366×768 screen, pushing Solve off it.
  auto dock = [this](const QString& title, const QString& name, QWidget* w, Qt::DockWidgetArea area,
                     bool scroll = false) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(name);  // the key of its saved state
    if (scroll) {
      auto* scrollArea = new QScrollArea;
      scrollArea->setWidget(w);
      scrollArea->setWidgetResizable(true);
      scrollArea->setFrameShape(QFrame::NoFrame);
      d->setWidget(scrollArea);
    } else {
      d->setWidget(w);
    }
    addDockWidget(area, d);
    return d;
  };
  // Samples
  auto* samples = new QWidget;
  auto* sl = new QVBoxLayout(samples);
  sl->setContentsMargins(2, 2, 2, 2);
  table_ = new SampleTable;  // its columns fit the narrow dock (SampleTable.h)
  model_ = new SampleTableModel(this);
  table_->setModel(model_);
  sl->addWidget(table_);
  connect(model_, &SampleTableModel::includeToggled, this, [this](int row, bool include) {
    const auto& samples = doc_.samples();
    if (include && row >= 0 && static_cast<size_t>(row) < samples.size() &&
        samples[static_cast<size_t>(row)].state == session::SampleState::Detected) {
      // Excluded automatically as an outlier: keep it (the rejection then leaves it in).
      auto kept = samples;
      kept[static_cast<size_t>(row)].keep = true;
      doc_.undoStack()->push(new SetSamplesCommand(
          &doc_, kept,
          tr("Keep sample %1").arg(QString::fromStdString(kept[static_cast<size_t>(row)].id))));
      return;
    }
    doc_.undoStack()->push(
        new SetExcludedCommand(&doc_, {static_cast<size_t>(row)}, !include,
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
  magnification_->setToolTip(
      tr("How many times the residual vectors (predicted − detected "
         "corner) are drawn longer than they are"));
  magRow->addWidget(magnification_);
  magRow->addStretch(1);
  il->addLayout(magRow);
  connect(magnification_, &QDoubleSpinBox::valueChanged, image_,
          &widgets::ImageView::setMagnification);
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
    p->setToolTip(tr("Click a sample's point or bar to select it; drag to pan, wheel to zoom"));
    connect(p, &widgets::PlotView::samplePicked, this, &MainWindow::selectSample);
    plots_.push_back(p);
    plotTabs_->addTab(p, name);
  }
  dock(tr("Plots"), "dock_plots", plotTabs_, Qt::BottomDockWidgetArea);

  solver_ = new SolverPanel;
  auto* solverDock = dock(tr("Solver"), "dock_solver", solver_, Qt::RightDockWidgetArea, true);
  connect(solver_, &SolverPanel::settingsEdited, this,
          [this](const SolverSettings& s, const QString& what) {
            doc_.undoStack()->push(new SetSettingsCommand(&doc_, s, what));
          });
  connect(solver_, &SolverPanel::solveRequested, this, &MainWindow::solve);
  connect(solver_, &SolverPanel::cancelRequested, this, &MainWindow::cancelSolve);
  connect(solver_, &SolverPanel::methodChosen, this, [this](int i) { doc_.setDisplayedMethod(i); });

  result_ = new ResultPanel;
  auto* resultDock = dock(tr("Result"), "dock_result", result_, Qt::RightDockWidgetArea, true);
  connect(result_, &ResultPanel::exportRequested, this, &MainWindow::openExportDialog);

  guided_ = new GuidedPanel;
  auto* guidedDock =
      dock(tr("Guided calibration"), "dock_guided", guided_, Qt::LeftDockWidgetArea, true);
  connect(guided_, &GuidedPanel::retakeSampleActivated, this, &MainWindow::selectSample);
  connect(guided_, &GuidedPanel::adviceUpdated, this, &MainWindow::updateSuggestion);
  connect(guided_, &GuidedPanel::limitsChanged, this, &MainWindow::scheduleRefresh);

  live_ = new LivePanel(&doc_);
  connect(guided_, &GuidedPanel::limitsChanged, live_, [this] {
    live_->setGuidedOptions(guided_->options());
    live_->setRobotConvention(guided_->robotConvention());
  });
  live_->setRobotConvention(guided_->robotConvention());
  auto* liveDock = dock(tr("Live acquisition"), "dock_live", live_, Qt::RightDockWidgetArea, true);
  // One suggestion on screen: whose it is depends on the connection and on which tab is up.
  connect(liveDock, &QDockWidget::visibilityChanged, this, [this](bool inView) {
    liveInView_ = inView;
    updateSuggestionOwner();
  });
  auto owner = [this] { QTimer::singleShot(0, this, &MainWindow::updateSuggestionOwner); };
  connect(live_->acquisition(), &LiveAcquisition::connected, this, owner);
  connect(live_->acquisition(), &LiveAcquisition::disconnected, this, owner);
  connect(live_, &LivePanel::adviceUpdated, this, &MainWindow::updateSuggestion);
  connect(live_, &LivePanel::statusMessage, this, [this](const QString& t, bool error) {
    if (error)
      reportError(t);  // in the banner too: a sample not taken must be seen
    else
      setMessage(t, false);
  });
  connect(live_, &LivePanel::sessionCreated, this,
          [this](const QString& file) { addRecent(file); });
  connect(live_, &LivePanel::sampleRecorded, this,
          [this] { selectSample(static_cast<int>(doc_.samples().size()) - 1); });
  auto* takeShortcut = new QAction(tr("Take Sample"), this);
  takeShortcut->setShortcut(QKeySequence(Qt::Key_F9));
  takeShortcut->setShortcutContext(Qt::ApplicationShortcut);
  connect(takeShortcut, &QAction::triggered, live_, &LivePanel::takeSample);
  addAction(takeShortcut);
  tabifyDockWidget(imageDock, liveDock);
  imageDock->raise();

  tabifyDockWidget(solverDock, resultDock);
  auto* intrinsics = new IntrinsicsPanel(&doc_);
  tabifyDockWidget(resultDock, dock(tr("Intrinsics"), "dock_intrinsics", intrinsics,
                                    Qt::RightDockWidgetArea, true));
  connect(intrinsics, &IntrinsicsPanel::statusMessage, this,
          [this](const QString& t, bool error) { setMessage(t, error); });
  solverDock->raise();
  tabifyDockWidget(samplesDock, guidedDock);
  samplesDock->raise();
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&New"), QKeySequence::New, this, [this] {
    if (!maybeSave()) return;
    dropStaleAutosave();
    doc_.clear();
    selected_ = -1;
    offerRecovery();  // a new session that was never saved, left by a crash
  });
  file->addAction(tr("&Open…"), QKeySequence::Open, this, [this] {
    if (!maybeSave()) return;
    const QString p = QFileDialog::getOpenFileName(
        this, tr("Open session"), QString(), tr("Sessions (session.json *.json);;All files (*)"));
    if (!p.isEmpty()) openPath(p);
  });
  file->addAction(tr("Open &Folder…"), QKeySequence(tr("Ctrl+Shift+O")), this, [this] {
    if (!maybeSave()) return;
    const QString p = QFileDialog::getExistingDirectory(
        this, tr("Folder with robot_poses.csv and camera_poses.csv"));
    if (!p.isEmpty()) openPath(p);
  });
  recentMenu_ = file->addMenu(tr("Open &Recent"));
  file->addAction(tr("&Import Pose CSV…"), QKeySequence(tr("Ctrl+I")), this,
                  &MainWindow::importCsvDialog);
  file->addAction(tr("Import easy_&handeye Samples…"), this, &MainWindow::importEasyHandEyeDialog);
  file->addSeparator();
  file->addAction(tr("&Save"), QKeySequence::Save, this, [this] {
    if (doc_.filePath().isEmpty()) {
      const QString p = QFileDialog::getSaveFileName(this, tr("Save session"), "session.json",
                                                     tr("Sessions (*.json)"));
      if (!p.isEmpty()) saveTo(p);
    } else {
      saveTo(doc_.filePath());
    }
  });
  file->addAction(tr("Save &As…"), QKeySequence::SaveAs, this, [this] {
    const QString p = QFileDialog::getSaveFileName(this, tr("Save session"), "session.json",
                                                   tr("Sessions (*.json)"));
    if (!p.isEmpty()) saveTo(p);
  });
  file->addAction(tr("Recover &Autosave"), this, [this] { recoverAutosave(); });
  file->addSeparator();
  file->addAction(tr("&Export…"), QKeySequence(tr("Ctrl+E")), this, &MainWindow::openExportDialog)
      ->setToolTip(tr("The transform for ROS 2 / ROS 1, URDF, OpenCV, easy_handeye, or the "
                      "samples for MoveIt, easy_handeye and CSV"));
  file->addAction(tr("Export &Report…"), QKeySequence(tr("Ctrl+Shift+E")), this,
                  &MainWindow::exportReport);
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
  edit->addAction(tr("E&xclude Selected Samples"), QKeySequence(tr("X")), this,
                  [this] { excludeSelected(true); });
  edit->addAction(tr("I&nclude Selected Samples"), QKeySequence(tr("Shift+X")), this,
                  [this] { excludeSelected(false); });
  edit->addAction(tr("&Keep Selected Samples (never exclude them automatically)"),
                  QKeySequence(tr("Ctrl+K")), this, [this] { keepSelected(true); });
  edit->addAction(tr("&Remove Selected Samples"), QKeySequence::Delete, this,
                  &MainWindow::removeSelected);
  edit->addAction(tr("Select &Next Sample"), QKeySequence(tr("J")), this, [this] {
    if (!snapshot_->samples.empty())
      selectSample((selected_ + 1) % static_cast<int>(snapshot_->samples.size()));
  });
  edit->addAction(tr("Select &Previous Sample"), QKeySequence(tr("K")), this, [this] {
    const int n = static_cast<int>(snapshot_->samples.size());
    if (n > 0) selectSample((selected_ - 1 + n) % n);
  });

  viewMenu_ = menuBar()->addMenu(tr("&View"));
  for (auto* d : findChildren<QDockWidget*>()) viewMenu_->addAction(d->toggleViewAction());
  viewMenu_->addSeparator();
  viewMenu_->addAction(tr("Reset &Camera"), QKeySequence(tr("Ctrl+R")), this,
                       [this] { scene_->resetCamera(); });
  viewMenu_->addAction(tr("Reset &Layout"), this, [this] {
    showPage(Page::HandEye);
    restoreState(defaultState_);
    // The default state has the docks but not sizes for this window: fit them again, once
    // the restored layout is in place.
    QTimer::singleShot(0, this, &MainWindow::fitDocksToWindow);
  });
  viewMenu_->addSeparator();
  for (QAction* a : pageActions_) viewMenu_->addAction(a);

  QMenu* calib = menuBar()->addMenu(tr("&Calibrate"));
  calib->addAction(tr("&Solve / Run Page"), QKeySequence(tr("F5")), this,
                   &MainWindow::runCurrentPage);
  calib->addAction(tr("&Cancel"), QKeySequence(tr("Esc")), this, &MainWindow::cancelCurrentPage);

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&Guided Calibration"), QKeySequence::HelpContents, this, [this] {
    if (auto* d = findChild<QDockWidget*>("dock_guided")) {
      d->show();
      d->raise();
    }
  });
  help->addAction(tr("&About HandEye Workbench"), this, [this] {
    QMessageBox::about(
        this, tr("About HandEye Workbench"),
        tr("<b>HandEye Workbench 0.1.0</b><p>Hand-eye and robot-world calibration after F. "
           "Dornaika's "
           "1995 thesis: AX = XB solvers, screw-invariant diagnostics, uncertainty.</p>"
           "<p>Rendering: VTK %1 on Qt %2, software OpenGL (Mesa llvmpipe).</p>")
            .arg("9.1")
            .arg(qVersion()));
  });
}

void MainWindow::updateSuggestion() {
  const jobs::Proposal* p = nullptr;
  if (live_->acquisition()->isConnected() && live_->proposal() && live_->proposal()->found())
    p = &*live_->proposal();
  else if (guided_->proposal() && guided_->proposal()->found())
    p = &*guided_->proposal();
  std::optional<geometry::Rigid3> pose, mount;
  if (p && p->next().baseFromGripper) {
    pose = p->next().baseFromGripper;
    mount = p->gripperFromCamera;
  }
  auto same = [](const std::optional<geometry::Rigid3>& a,
                 const std::optional<geometry::Rigid3>& b) {
    return a.has_value() == b.has_value() && (!a || a->matrix() == b->matrix());
  };
  if (same(pose, suggestedPose_) && same(mount, suggestedMount_)) return;
  suggestedPose_ = pose;
  suggestedMount_ = mount;
  if (!snapshot_) return;
  auto next = std::make_shared<widgets::SceneSnapshot>(*snapshot_);
  applySuggestion(*next);
  snapshot_ = std::move(next);
  scene_->setSnapshot(snapshot_);
}

void MainWindow::updateSuggestionOwner() {
  // The live panel's text has the distance to go from the robot's pose: it is the one while
  // connected and in view; else the guided panel's (one policy, so the same pose).
  guided_->setSuggestionShownElsewhere(live_->acquisition()->isConnected() && liveInView_);
}

void MainWindow::restoreCamera(bool opened) {
  if (!opened || doc_.filePath().isEmpty()) return;
  std::vector<double> numbers;
  for (const QVariant& v : QSettings().value(sessionSettingKey("camera", doc_.filePath())).toList())
    numbers.push_back(v.toDouble());
  if (auto camera = widgets::SceneCamera::fromNumbers(numbers)) scene_->setCamera(*camera);
}

void MainWindow::applySuggestion(widgets::SceneSnapshot& snap) const {
  snap.suggestedBaseFromGripper = suggestedPose_;
  // The solved mount when there is one: the ghost camera is where the camera will be.
  snap.suggestedGripperFromCamera =
      snap.gripperFromCamera ? snap.gripperFromCamera : suggestedMount_;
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
  applySuggestion(*next);
  snapshot_ = std::move(next);
  model_->setSnapshot(snapshot_);
  scene_->setSnapshot(snapshot_);
  for (auto* p : plots_) p->setSnapshot(snapshot_);
  solver_->setFrom(doc_);
  result_->setFrom(doc_);
  guided_->setFrom(doc_, snapshot_);
  if (live_->isVisible()) live_->documentChanged();
  const widgets::SampleView* s =
      selected_ >= 0 ? &snapshot_->samples[static_cast<size_t>(selected_)] : nullptr;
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
  image_->setSample(index >= 0 ? &snapshot_->samples[static_cast<size_t>(index)] : nullptr,
                    snapshot_->camera, 1.0);
  // The selection survives a reopen: remembered per session file (not in the file, which a
  // selection must not make modified).
  if (!doc_.filePath().isEmpty())
    QSettings().setValue(
        sessionSettingKey("selection", doc_.filePath()),
        index >= 0 ? QString::fromStdString(snapshot_->samples[static_cast<size_t>(index)].id)
                   : QString());
  if (index >= 0) {
    const auto& s = snapshot_->samples[static_cast<size_t>(index)];
    setMessage(QString("%1: %2%3")
                   .arg(QString::fromStdString(s.id), widgets::sampleStateName(s.state),
                        s.reason.empty() ? QString() : " — " + QString::fromStdString(s.reason)));
  }
}

void MainWindow::updateTitle() {
  const QString name = doc_.filePath().isEmpty()
                           ? (doc_.title().isEmpty() ? tr("untitled") : doc_.title())
                           : QFileInfo(doc_.filePath()).fileName();
  setWindowTitle(QString("%1[*] — HandEye Workbench").arg(name));
  setWindowModified(doc_.isModified());
}

void MainWindow::setMessage(const QString& text, bool error) {
  lastMessage_ = text;
  status_->setText(text);
  status_->setStyleSheet(error ? "color: #b00000; font-weight: bold" : "");
}

QWidget* MainWindow::buildErrorBanner() {
  banner_ = new QFrame;
  banner_->setObjectName("errorBanner");
  banner_->setStyleSheet("#errorBanner { background: #fdecea; border-bottom: 1px solid #b00000; }");
  auto* row = new QHBoxLayout(banner_);
  row->setContentsMargins(8, 4, 4, 4);
  bannerText_ = new QLabel;
  bannerText_->setObjectName("errorBannerText");
  bannerText_->setWordWrap(true);
  bannerText_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  bannerText_->setStyleSheet("color: #b00000;");
  // A long path must wrap, not widen the window past the screen.
  bannerText_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  auto* dismiss = new QPushButton(tr("Dismiss"));
  dismiss->setObjectName("errorBannerDismiss");
  dismiss->setToolTip(tr("Hide this message (the status line keeps it)"));
  connect(dismiss, &QPushButton::clicked, this, &MainWindow::clearErrorBanner);
  row->addWidget(bannerText_, 1);
  row->addWidget(dismiss, 0, Qt::AlignTop);
  banner_->hide();
  return banner_;
}

void MainWindow::reportError(const QString& text, const QString& dialogTitle) {
  setMessage(text, true);
  bannerText_->setText(text);
  banner_->show();
  if (!dialogTitle.isEmpty() && dialogsEnabled()) QMessageBox::warning(this, dialogTitle, text);
}

void MainWindow::clearErrorBanner() {
  bannerText_->clear();
  banner_->hide();
}

QString MainWindow::errorBanner() const {
  return banner_->isHidden() ? QString() : bannerText_->text();
}

}  // namespace hew::gui
