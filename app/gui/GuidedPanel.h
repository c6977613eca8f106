#pragma once
// Guided calibration: setup → target → intrinsics → collect samples → solve → verify →
// export. While collecting it shows what the data constrains (axis coverage, angles, the
// smallest singular value of the stacked axes, the predicted uncertainty of X) and
// suggests the next pose within limits the user sets; while verifying it lists the samples
// to re-take. Both come from the one guided policy, core/jobs/GuidedAcquisition (run in a
// worker), whose limits this panel edits for the live panel too.

#include "gui/SessionDocument.h"
#include "jobs/GuidedAcquisition.h"

#include <QWidget>

#include <optional>

class QLabel;
class QComboBox;
class QListWidget;
class QDoubleSpinBox;

namespace hew::gui {

class AxisCoverageWidget;

class GuidedPanel : public QWidget {
  Q_OBJECT
 public:
  explicit GuidedPanel(QWidget* parent = nullptr);
  void setFrom(const SessionDocument& doc, std::shared_ptr<const widgets::SceneSnapshot> snapshot);
  // The next-pose text (SuggestionText.h), also while the live panel shows it instead.
  QString suggestionText() const { return suggestionText_; }
  // True while the live panel shows the suggestion (connected and on screen): this panel then
  // says where it is, so that one suggestion is on screen.
  void setSuggestionShownElsewhere(bool elsewhere);
  int currentStep() const { return currentStep_; }
  // The policy's options with the limits the user set (the live panel uses them too).
  jobs::GuidedAcquisitionOptions options() const;
  // The robot convention the suggested pose is written in ("" base_from_gripper, or a preset of
  // session::RobotPoseFormat: "ur", "kuka", …), remembered across runs.
  QString robotConvention() const;
  // The proposal on display (computed in a worker; empty before the first answer).
  const std::optional<jobs::Proposal>& proposal() const { return proposal_; }
  // True while the newest request is still being computed.
  bool advicePending() const { return applied_ != generation_; }

 signals:
  void retakeSampleActivated(int sampleIndex);
  void limitsChanged();
  // A new proposal (computed in a worker) is on display.
  void adviceUpdated();

 protected:
  void showEvent(QShowEvent* e) override;
  bool eventFilter(QObject* watched, QEvent* e) override;

 private:
  const SessionDocument* pendingDoc_ = nullptr;  // the window's document (outlives the panel)
  std::shared_ptr<const widgets::SceneSnapshot> pendingSnapshot_;
  bool stale_ = false;
  // What the steps and texts need besides the policy's answer (taken on the GUI thread).
  struct Context {
    jobs::GuidedInput in;
    bool solved = false, exported = false, hasTarget = false, cameraKnown = false;
    QString exportedTo;
    QString setup, target, camera, degenerateReason;
  };
  void apply(const Context& c, const jobs::Proposal& p);
  void listRetakes(const std::vector<jobs::Retake>& retakes, const widgets::SceneSnapshot& snap);
  int generation_ = 0;
  int applied_ = 0;
  std::optional<jobs::Proposal> proposal_;
  QString suggestionText_;
  bool suggestionElsewhere_ = false;
  void showSuggestion();
  void fitSteps();
  QListWidget* steps_;
  QComboBox* convention_ = nullptr;
  AxisCoverageWidget* coverage_;
  QLabel* metrics_;
  QLabel* suggestion_;
  QListWidget* retake_;
  QDoubleSpinBox* maxTilt_;
  QDoubleSpinBox* maxMove_;
  QDoubleSpinBox* maxHeight_;
  QDoubleSpinBox* maxRadius_;
  std::vector<int> retakeIndex_;
  int currentStep_ = 0;
};

}  // namespace hew::gui
