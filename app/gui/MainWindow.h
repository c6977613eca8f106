#pragma once
// The workbench window: the 3D view in the centre; dockable panels for the sample list,
// the image, the plots, the solver, the result and the guided mode (layout saved in
// QSettings); File/Edit/View/Calibrate/Help menus with the usual shortcuts; opening,
// solving and the report run as core jobs (core/jobs) in one JobRunner with progress and
// cancel; undo/redo; atomic save, autosave and recovery, recent files, drag and drop.
// Selection is linked across every view. The file lifecycle, solving and import live in
// MainWindowDocument.cpp. Two more pages share the window through a mode switch (toolbar,
// View menu, Ctrl+1/2/3; MainWindowPages.cpp): self-calibration without a target (thesis
// chapter 3) and visual servoing (chapter 5); each runs its own jobs and hides the docks.

#include "base/Progress.h"
#include "gui/JobRunner.h"
#include "gui/SessionDocument.h"

#include <QMainWindow>
#include <QSizePolicy>
#include <QTimer>

#include <vector>

class QTableView;
class QProgressBar;
class QPushButton;
class QLabel;
class QMenu;
class QDockWidget;
class QTabWidget;
class QDoubleSpinBox;
class QStackedWidget;
class QAction;

namespace hew::widgets {
class SceneView;
class ImageView;
class PlotView;
}  // namespace hew::widgets

namespace hew::gui {

// The settings key of what the workbench remembers per session file outside the file (the
// selected sample, the 3D camera): "kind/<absolute path>".
QString sessionSettingKey(const char* kind, const QString& sessionFile);

class SampleTableModel;
class SolverPanel;
class ResultPanel;
class GuidedPanel;
class LivePanel;
class SelfCalibPanel;
class ServoPanel;
class ExportDialog;

// What the central area shows: the hand-eye workbench (3D view and its docks) or a page.
enum class Page { HandEye = 0, SelfCalibration = 1, Servo = 2 };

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
  SessionDocument* document() { return &doc_; }
  JobRunner* jobRunner() { return &job_; }
  // Autosave (MainWindowAutosave.cpp): one file per session source (SessionDocument::source;
  // "untitled" for a new session), written every 30 s while there are unsaved changes, and
  // removed once stale: saved, closed or replaced with nothing unsaved, discarded, or back at
  // the file's state.
  QString autosavePath() const;
  bool writeAutosave();
  // Replaces the document with its autosave as one undoable edit (samples, settings,
  // intrinsics, result); the autosave stays until the document is saved or discarded.
  bool recoverAutosave();
  // Called when a session was opened or imported, and at a start without one: when the
  // source's autosave differs from what was opened and is not older than the source, asks
  // whether to recover it. Yes recovers; No deletes the autosave (the session stays as it was
  // saved, and the next opening asks nothing). An autosave equal to the session is deleted.
  void offerRecovery();
  // File ▸ Import Pose CSV… and File ▸ Import easy_handeye Samples… (and a drop of two CSVs).
  void importCsv(const QString& robot, const QString& camera);
  void importEasyHandEye(const QString& path);
  // Writes the report of the current result into `dir` (figures on the render thread);
  // reportWritten tells when it is done.
  void writeReport(const QString& dir);
  widgets::SceneView* sceneView() { return scene_; }
  LivePanel* livePanel() { return live_; }
  const widgets::SceneSnapshot& snapshot() const { return *snapshot_; }
  QString lastMessage() const { return lastMessage_; }
  // The error banner above the 3D view and pages: its text while shown, else "".
  QString errorBanner() const;
  // The mode switch: a page takes the central area and hides the hand-eye docks, which come
  // back as they were when the hand-eye page returns.
  void showPage(Page page);
  // File ▸ Export…: the export dialog on the document as it is now (non-modal, one at a time);
  // null when there is nothing to export.
  ExportDialog* openExportDialog();
  Page page() const { return page_; }
  SelfCalibPanel* selfCalibPanel() { return selfCalib_; }
  ServoPanel* servoPanel() { return servo_; }

 signals:
  void solveFinished(bool ok);
  // A core session finished opening (after its detection worker, when it needed one).
  void sessionOpened(bool ok);
  void refreshed();
  void reportWritten(bool ok);

 protected:
  void closeEvent(QCloseEvent* e) override;
  void showEvent(QShowEvent* e) override;
  void dragEnterEvent(QDragEnterEvent* e) override;
  void dropEvent(QDropEvent* e) override;

 private:
  void startPrepare(session::Session s, const QString& sessionFile, const QString& title);
  // `source`: where the session came from, when not `recentPath` (or else `sessionFile`).
  void finishOpen(session::Session s, const QString& sessionFile, const QString& title,
                  const QString& recentPath, const QString& source = {});
  void onAutosaveTimer();
  void dropStaleAutosave();  // the autosave this window wrote, when nothing is unsaved
  void removeAutosave();     // the document's autosave (and the one this window wrote)
  // The autosave at `path`, already read, onto the undo stack (recoverAutosave, offerRecovery).
  void adoptRecovered(session::Session recovered, const QString& path);
  void onJobFinished(const JobOutput& out);
  void buildMenus();
  void buildDocks();
  void fitDocksToWindow();
  void buildPages();
  // The page stack's minimum is the current page's (a hidden page's is ignored).
  void minimumFromCurrentPage();
  void runCurrentPage();     // F5: solve, or the page's run
  void cancelCurrentPage();  // Esc: cancel the solve, or the page's run
  void scheduleRefresh();
  // The ghost of the next pose in the 3D view: the live panel's suggestion while connected,
  // else the guided panel's (one policy: the same pose).
  void updateSuggestion();
  void applySuggestion(widgets::SceneSnapshot& snap) const;
  // Which panel shows the next-pose text (only one does): the live one while connected and
  // on screen, else the guided one.
  void updateSuggestionOwner();
  // The 3D camera remembered for the session just opened (settings, per file), if any.
  void restoreCamera(bool opened);
  void refresh();
  void updateTitle();
  void addRecent(const QString& path);
  void rebuildRecentMenu();
  void setMessage(const QString& text, bool error = false);
  // An error a technician must see: the status line, the banner, and a warning dialog titled
  // `dialogTitle` when one is given (and dialogs are on). The text names the file (and line)
  // and says what to do.
  void reportError(const QString& text, const QString& dialogTitle = {});
  void clearErrorBanner();
  QWidget* buildErrorBanner();
  void excludeSelected(bool exclude);
  void keepSelected(bool keep);
  void removeSelected();
  bool maybeSave();
  std::vector<size_t> selectedRows() const;
  void exportReport();
  void importCsvDialog();
  void importEasyHandEyeDialog();
  void onSolveFinished(const JobOutput& out);
  void onPrepareFinished(const JobOutput& out);
  // `from`: the file the samples came from (named in an error).
  void appendSamples(session::Session imported, const QString& what, const QString& from);
  void reportRejected();

  SessionDocument doc_;
  JobRunner job_;
  // What every view draws; immutable and shared with them (selection is selected_).
  std::shared_ptr<const widgets::SceneSnapshot> snapshot_ =
      std::make_shared<const widgets::SceneSnapshot>();
  int selected_ = -1;
  std::optional<geometry::Rigid3> suggestedPose_, suggestedMount_;
  bool liveInView_ = false;  // the live dock is on screen (not behind another tab)
  QTimer* refreshTimer_ = nullptr;
  std::shared_ptr<widgets::SceneSnapshot> precomputed_;  // built by the solve worker
  int solveStartIndex_ = -1;                             // undo index when the solve started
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
  QWidget* banner_ = nullptr;
  QLabel* bannerText_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  QMenu* viewMenu_ = nullptr;
  QTimer autosave_;
  QString ownedAutosave_;
  QString preparing_;  // the session file the open job prepares  // the autosave file this window
                       // last wrote or recovered
  QByteArray defaultState_;
  bool docksFitted_ = false;  // the first show sizes the docks, unless a saved layout did
  QStackedWidget* pages_ = nullptr;
  std::vector<QSizePolicy> pagePolicies_;  // each page's own, restored when it is shown
  SelfCalibPanel* selfCalib_ = nullptr;
  ServoPanel* servo_ = nullptr;
  QAction* pageActions_[3] = {nullptr, nullptr, nullptr};
  Page page_ = Page::HandEye;
  QByteArray handEyeState_;  // the docks as they were when a page took over
};

}  // namespace hew::gui
