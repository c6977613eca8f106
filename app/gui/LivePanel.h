#pragma once
// The live view (issue 7): connect a camera and a robot (or the simulated cell), see the
// stream with the target detection overlaid at frame rate, the robot's pose and status,
// camera settings, "Take sample" (F9), and the guided mode's next pose against the live
// pose (distance to go in degrees and millimetres). Only the simulated arm can be sent to
// the suggestion; a real robot is moved by the technician. The suggestion, the back-off and
// the limits are those of the one guided policy, core/jobs/GuidedAcquisition, with the
// options the guided panel edits (setGuidedOptions), so both panels show the same pose.

#include "gui/LiveAcquisition.h"
#include "gui/SessionDocument.h"
#include "jobs/GuidedAcquisition.h"

#include <QWidget>

#include <optional>

class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QDoubleSpinBox;

namespace hew::gui {

class LiveImageView : public QWidget {
  Q_OBJECT
 public:
  explicit LiveImageView(QWidget* parent = nullptr);
  void setFrame(const LiveFrame& f);
  const LiveFrame& frame() const { return frame_; }
  QSize sizeHint() const override { return {480, 360}; }

 protected:
  void paintEvent(QPaintEvent* e) override;

 private:
  LiveFrame frame_;
};

class LivePanel : public QWidget {
  Q_OBJECT
 public:
  explicit LivePanel(SessionDocument* doc, QWidget* parent = nullptr);
  ~LivePanel() override;
  // The document changed (a sample was added, a solve finished): recompute the suggestion.
  void documentChanged();
  LiveAcquisition* acquisition() { return &live_; }
  long long framesShown() const { return frames_; }
  bool lastFrameHadTarget() const { return lastFound_; }
  const std::optional<acquisition::PoseSuggestion>& suggestion() const { return suggestion_; }
  // The policy's answer on display (found or not), and the options it was asked with.
  const std::optional<jobs::Proposal>& proposal() const { return proposal_; }
  void setGuidedOptions(const jobs::GuidedAcquisitionOptions& options);
  // The convention the target pose is written in (GuidedPanel::robotConvention).
  void setRobotConvention(const QString& preset);
  // True while the newest next-pose request is still being computed.
  bool advicePending() const { return adviceApplied_ != adviceGeneration_; }

 public slots:
  void connectOrDisconnect();
  void takeSample();
  void moveSimulatedRobotToSuggestion();

 signals:
  void statusMessage(const QString& text, bool error);
  // A session file was created for live samples (the window opens it).
  void sessionCreated(const QString& sessionFile);
  void sampleRecorded(const QString& id);
  // A new next-pose suggestion (computed in a worker) is on display.
  void adviceUpdated();

 protected:
  void showEvent(QShowEvent* e) override;

 private:
  void onConnected(bool ok, const QString& message, const LiveSourceInfo& info);
  void onPose(const LivePose& p);
  void updateDistance();
  QString ensureSessionFile(QString* why);
  SessionDocument* doc_;
  LiveAcquisition live_;
  LiveImageView* view_;
  QComboBox* camera_;
  QComboBox* robot_;
  QLineEdit* sessionDir_;
  QPushButton* connect_;
  QPushButton* reconnect_;
  QPushButton* take_;
  QPushButton* move_;
  QLineEdit* manualPose_;
  QPushButton* setPose_;
  QDoubleSpinBox* exposure_;
  QDoubleSpinBox* gain_;
  QLabel* status_;
  QLabel* poseLabel_;
  QLabel* nextLabel_;
  LiveSourceInfo info_;
  std::optional<LivePose> pose_;
  jobs::GuidedAcquisitionOptions guidedOptions_;
  QString robotConvention_;
  std::optional<acquisition::PoseSuggestion> suggestion_;
  std::optional<jobs::Proposal> proposal_;
  jobs::GuidedInput proposalInput_;  // what proposal_ was computed from (for the back-off)
  bool nominalMount_ = false;  // the suggestion assumes a nominal camera mount (not solved yet)
  int adviceGeneration_ = 0;   // the newest advice request (older answers are dropped)
  int adviceApplied_ = 0;      // the request whose answer is on display
  bool taking_ = false;
  bool lastFound_ = false;
  long long frames_ = 0;
};

}  // namespace hew::gui
