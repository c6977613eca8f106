#pragma once
// The workbench window: the 3D view in the centre; dockable panels for the sample list,
// the image, the plots, the solver, the result and the guided mode (layout saved in
// QSettings); File/Edit/View/Calibrate/Help menus with the usual shortcuts; solves in a
// worker (SolveJob) with progress and cancel; undo/redo; atomic save, autosave and
// recovery, recent files, drag and drop. Selection is linked across every view.

#include "base/Progress.h"
#include "gui/SolveJob.h"
#include "gui/WorkbenchDocument.h"

#include <QFutureWatcher>
#include <QMainWindow>
#include <QTimer>

class QTableView;
class QProgressBar;
class QPushButton;
class QLabel;
class QMenu;
class QDockWidget;
class QTabWidget;
class QDoubleSpinBox;

namespace hew::widgets {
class SceneView;
class ImageView;
class PlotView;
}  // namespace hew::widgets

namespace hew::gui {

class SampleTableModel;
class SolverPanel;
class ResultPanel;
class GuidedPanel;
class LivePanel;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // Opens a session (document or CSV folder). Offers recovery when a newer autosave exists
  // (unless dialogs are disabled: HEW_NO_DIALOGS=1, as in the tests).
  bool openPath(const QString& path);
  bool saveTo(const QString& path);
  void solve();
  void cancelSolve();
  void selectSample(int index);
  int selectedSample() const { return selected_; }
  WorkbenchDocument* document() { return &doc_; }
  SolveJob* solveJob() { return &job_; }
  QString autosavePath() const;
  bool writeAutosave();
  bool recoverAutosave();
  widgets::SceneView* sceneView() { return scene_; }
  LivePanel* livePanel() { return live_; }
  const widgets::SceneSnapshot& snapshot() const { return *snapshot_; }
  QString lastMessage() const { return lastMessage_; }

 signals:
  void solveFinished(bool ok);
  // A core session finished opening (after its detection worker, when it needed one).
  void sessionOpened(bool ok);
  void refreshed();

 protected:
  void closeEvent(QCloseEvent* e) override;
  void dragEnterEvent(QDragEnterEvent* e) override;
  void dropEvent(QDropEvent* e) override;

 private:
  bool openCoreSession(const QString& sessionFile);
  void buildMenus();
  void buildDocks();
  void scheduleRefresh();
  void refresh();
  void updateTitle();
  void addRecent(const QString& path);
  void rebuildRecentMenu();
  void setMessage(const QString& text, bool error = false);
  void excludeSelected(bool exclude);
  void removeSelected();
  bool maybeSave();
  std::vector<size_t> selectedRows() const;
  void exportResult();
  void exportReport();
  void importCsvDialog();
  void onSolveFinished(const SolveOutcome& o);

  WorkbenchDocument doc_;
  SolveJob job_;
  // What every view draws; immutable and shared with them (selection is selected_).
  std::shared_ptr<const widgets::SceneSnapshot> snapshot_ = std::make_shared<const widgets::SceneSnapshot>();
  int selected_ = -1;
  QTimer* refreshTimer_ = nullptr;
  std::shared_ptr<widgets::SceneSnapshot> precomputed_;  // built by the solve worker
  int solveStartIndex_ = -1;                           // undo index when the solve started
  std::unique_ptr<QFutureWatcherBase> prepareWatcher_;  // detection of an opened core session
  std::shared_ptr<hew::StopSource> prepareStop_;
  bool selecting_ = false;
  QString lastMessage_;

  widgets::SceneView* scene_ = nullptr;
  widgets::ImageView* image_ = nullptr;
  std::vector<widgets::PlotView*> plots_;
  QTabWidget* plotTabs_ = nullptr;
  QTableView* table_ = nullptr;
  SampleTableModel* model_ = nullptr;
  SolverPanel* solver_ = nullptr;
  LivePanel* live_ = nullptr;
  ResultPanel* result_ = nullptr;
  GuidedPanel* guided_ = nullptr;
  QDoubleSpinBox* magnification_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QPushButton* cancel_ = nullptr;
  QLabel* status_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  QMenu* viewMenu_ = nullptr;
  QTimer autosave_;
  QByteArray defaultState_;
};

}  // namespace hew::gui
