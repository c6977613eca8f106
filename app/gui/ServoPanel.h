#pragma once
// The visual-servoing page (thesis chapter 5, issue 14): one image-based servo on the §5.7
// simulated cell, the same servo::ServoSimulation that `servo --sim` runs. The controller's
// parameters (gain g, t_e, tolerance, Jacobian variable or constant, the error case a–f, the
// experiment, exact projections or rendered blobs with the windowed tracker) are edited
// here; Start runs the loop in this page's JobRunner, Stop cancels it. While it runs, the
// worker appends each step to a shared trace that a GUI timer reads (no view is touched
// from the worker), so the image-plane trajectories and the ‖s* − s‖ curve grow live; the
// 3D view of the gripper's path is drawn when the run ends.

#include "gui/JobRunner.h"
#include "servo/ServoSimulation.h"

#include <QElapsedTimer>
#include <QTimer>
#include <QWidget>

#include <memory>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSpinBox;

namespace hew::widgets {
class ChartView;
class SceneView;
}  // namespace hew::widgets

namespace hew::gui {

class ServoImageView;

// A copy of a run as far as it went: s*, every recorded step, how it ended.
struct ServoTrace {
  std::vector<Eigen::Vector2d> goalPx;
  std::vector<servo::ServoSimStep> steps;
  bool finished = false, converged = false;
  int iterations = 0;
  double finalErrorPx = -1;
  std::string stopReason;
};

class ServoPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ServoPanel(QWidget* parent = nullptr);
  ~ServoPanel() override;

  void start();  // ignored while a run is going
  void stop();   // asks the loop to stop; the runner returns to Idle
  // Pause holds the loop after its current step; Step, while paused, lets one more through.
  void setPaused(bool paused);
  bool isPaused() const;
  void stepOnce();
  JobRunner* jobRunner() { return &job_; }
  servo::ServoSimOptions simOptions() const;  // the page's settings as the core takes them
  ServoTrace trace() const;                   // what the page shows now (a copy)
  QString summaryText() const;

 signals:
  void statusMessage(const QString& text, bool error);
  void runFinished(bool converged);

 private:
  struct Shared;
  QWidget* buildSettings();
  QWidget* buildControllerBox();  // g, t_e, tolerance, Jacobian, iterations
  void onFinished(const JobOutput& out);
  void pullTrace();  // GUI thread: copies the worker's new steps and redraws
  void redraw();
  void setRunning(bool running);

  JobRunner job_;
  std::shared_ptr<Shared> shared_;
  ServoTrace shown_;
  QTimer poll_;
  QComboBox* experiment_ = nullptr;
  QComboBox* errorCase_ = nullptr;
  QComboBox* jacobian_ = nullptr;
  QDoubleSpinBox* gain_ = nullptr;
  QDoubleSpinBox* period_ = nullptr;
  QDoubleSpinBox* tolerance_ = nullptr;
  QSpinBox* maxIterations_ = nullptr;
  QComboBox* sensor_ = nullptr;
  QComboBox* window_ = nullptr;
  QDoubleSpinBox* noise_ = nullptr;
  QPushButton* start_ = nullptr;
  QPushButton* stop_ = nullptr;
  QPushButton* pause_ = nullptr;
  QElapsedTimer sceneClock_;  // the 3D tab's last update while running
  bool sceneFramed_ = false;
  QPushButton* step_ = nullptr;
  QLabel* summary_ = nullptr;
  ServoImageView* image_ = nullptr;
  widgets::ChartView* errorNorm_ = nullptr;
  widgets::ChartView* components_ = nullptr;
  widgets::SceneView* scene_ = nullptr;
};

}  // namespace hew::gui
