#pragma once
// The intrinsics dock: what the session's camera is (K, image size, distortion model and
// coefficients, where it came from, the calibration RMS), Load… (OpenCV YAML/XML, ROS
// camera_info, ViSP XML through core/camera/IntrinsicsIo) and Save… (OpenCV or ROS), and
// Calibrate from the session's images with a chosen distortion model (plumb-bob, rational,
// fisheye) in a worker with progress and cancel (core/jobs/ImageIntrinsics). The calibration
// lists each image's RMS and highlights the outlier images; Apply makes it the session's
// camera. Loading and applying are undoable edits (DocumentCommands.h, SetIntrinsicsCommand):
// the target poses are estimated again with the new intrinsics.

#include "gui/JobRunner.h"
#include "jobs/ImageIntrinsics.h"

#include <QWidget>

#include <optional>

class QBoxLayout;
class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QTableWidget;

namespace hew::gui {

class SessionDocument;

class IntrinsicsPanel : public QWidget {
  Q_OBJECT
 public:
  explicit IntrinsicsPanel(SessionDocument* doc, QWidget* parent = nullptr);
  ~IntrinsicsPanel() override;

  // Loads `path` as the session's intrinsics (undoable). False, with the reason in the
  // panel's banner (naming the file), when the file cannot be read; the session is unchanged.
  bool loadFile(const QString& path);
  // Writes the session's intrinsics: a ROS camera_info YAML when `ros`, else OpenCV FileStorage
  // (YAML or XML from the extension).
  bool saveFile(const QString& path, bool ros);
  // Starts the calibration from the session's images with the model chosen in the combo.
  bool startCalibration();
  // Makes the finished calibration the session's intrinsics (undoable).
  bool applyCalibration();
  JobRunner* jobRunner() { return &job_; }
  QString bannerText() const;

 signals:
  void statusMessage(const QString& text, bool error);
  void calibrationFinished(bool ok);

 protected:
  void resizeEvent(QResizeEvent* e) override;

 private:
  void buildCameraBox();
  void buildCalibrationBox();
  void refresh();
  void showBanner(const QString& text, bool error);
  void onCalibrationFinished(const JobOutput& out);
  void fillViews(const jobs::ImageIntrinsicsOutcome& outcome);
  void discardCandidate();
  QString sizeWarning(const camera::CameraIntrinsics& k) const;

  SessionDocument* doc_;
  JobRunner job_;
  std::optional<jobs::ImageIntrinsicsOutcome> candidate_;
  std::vector<std::string> candidateIds_;  // the sample id of each candidate image
  int generation_ = 0;                     // bumped when another session is opened
  int startedGeneration_ = 0;              // generation_ when the running calibration started

  QBoxLayout* boxes_ = nullptr;  // the camera and the calibration boxes
  QLabel* banner_ = nullptr;
  QLabel* source_ = nullptr;
  QLabel* size_ = nullptr;
  QLabel* focal_ = nullptr;
  QLabel* centre_ = nullptr;
  QLabel* skew_ = nullptr;
  QLabel* model_ = nullptr;
  QLabel* coefficients_ = nullptr;
  QLabel* rms_ = nullptr;
  QPushButton* load_ = nullptr;
  QPushButton* save_ = nullptr;
  QComboBox* calibModel_ = nullptr;
  QPushButton* calibrate_ = nullptr;
  QPushButton* cancel_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* calibSummary_ = nullptr;
  QTableWidget* views_ = nullptr;
  QPushButton* apply_ = nullptr;
};

}  // namespace hew::gui
