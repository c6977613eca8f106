#pragma once
// The self-calibration page (thesis chapter 3, issue 13): hand-eye calibration without a
// target. Input: the synthetic Tab. 3.1 scene (with its truth) or an eye-in-hand session
// (target corners as anonymous points, or SIFT/ORB/AKAZE tracks), exactly what
// `selfcalibrate` takes (selfcalib/SelfCalibInput.h). The run is a core controller in this
// page's own JobRunner (progress, cancel); the page shows the recovered intrinsics and
// X = camera_from_gripper, their errors against the truth when the input is simulated, the
// residuals, the cameras and the reconstructed points in 3D, the per-image RMS and each
// image's tracks beside their reprojections.

#include "gui/JobRunner.h"
#include "selfcalib/SelfCalibInput.h"

#include <QWidget>

#include <memory>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QStackedWidget;
class QTextBrowser;

namespace hew::widgets {
class ChartView;
class ImageView;
class SceneView;
}  // namespace hew::widgets

namespace hew::gui {

// What one run made: its input (with the truth, when simulated) and the result.
struct SelfCalibOutcome {
  selfcalib::SelfCalibInput input;
  selfcalib::SelfCalibResult result;
  std::vector<selfcalib::ImageResiduals> residuals;  // per image: tracks and reprojections
};

class SelfCalibPanel : public QWidget {
  Q_OBJECT
 public:
  explicit SelfCalibPanel(QWidget* parent = nullptr);
  ~SelfCalibPanel() override;

  void run();     // starts a run with the page's settings (ignored while one runs)
  void cancel();  // asks the run to stop; the runner returns to Idle
  JobRunner* jobRunner() { return &job_; }
  // The last finished run (null before the first or after a failure).
  std::shared_ptr<const SelfCalibOutcome> outcome() const { return outcome_; }
  QString resultText() const;  // what the result pane shows, as plain text
  // The settings of the page as the core takes them (tests set them through the widgets).
  selfcalib::SceneOptions sceneOptions() const;
  selfcalib::SelfCalibSettings settings() const;
  void setSessionPath(const QString& path);

 signals:
  void statusMessage(const QString& text, bool error);
  void runFinished(bool ok);

 private:
  QWidget* buildInputBox();
  QWidget* buildBundleBox();
  void onFinished(const JobOutput& out);
  void showOutcome(const SelfCalibOutcome& o);
  void setRunning(bool running);
  QWidget* buildTrackView();
  void showImage(int index);  // the tracks of image `index` (0-based) and their reprojections

  JobRunner job_;
  std::shared_ptr<const SelfCalibOutcome> outcome_;
  QComboBox* source_ = nullptr;
  QStackedWidget* sourcePages_ = nullptr;
  QSpinBox* positions_ = nullptr;
  QDoubleSpinBox* noise_ = nullptr;
  QComboBox* motions_ = nullptr;
  QSpinBox* seed_ = nullptr;
  QLineEdit* sessionPath_ = nullptr;
  QComboBox* features_ = nullptr;
  QCheckBox* bundle_ = nullptr;
  QDoubleSpinBox* pixelSigma_ = nullptr;
  QDoubleSpinBox* robotSigmaDeg_ = nullptr;
  QDoubleSpinBox* robotSigmaMm_ = nullptr;
  QPushButton* run_ = nullptr;
  QPushButton* cancel_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* status_ = nullptr;
  QTextBrowser* text_ = nullptr;
  widgets::SceneView* scene_ = nullptr;
  widgets::ChartView* residuals_ = nullptr;
  QSpinBox* imageIndex_ = nullptr;
  QLabel* imageNote_ = nullptr;
  widgets::ImageView* image_ = nullptr;
};

}  // namespace hew::gui
