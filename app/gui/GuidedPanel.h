#pragma once
// Guided calibration: setup → target → intrinsics → collect samples → solve → verify →
// export. While collecting it shows what the data constrains (axis coverage, angles, the
// smallest singular value of the stacked axes, the predicted uncertainty of X) and
// suggests the next pose (NextPoseAdvisor) within limits the user sets; while verifying it
// lists the samples to re-take with the reason core/ gives.

#include "gui/NextPoseAdvisor.h"
#include "gui/SessionDocument.h"

#include <QWidget>

class QLabel;
class QListWidget;
class QDoubleSpinBox;

namespace hew::gui {

class AxisCoverageWidget;

class GuidedPanel : public QWidget {
  Q_OBJECT
 public:
  explicit GuidedPanel(QWidget* parent = nullptr);
  void setFrom(const SessionDocument& doc, std::shared_ptr<const widgets::SceneSnapshot> snapshot);
  QString suggestionText() const;
  int currentStep() const { return currentStep_; }

 signals:
  void retakeSampleActivated(int sampleIndex);
  void limitsChanged();

 protected:
  void showEvent(QShowEvent* e) override;

 private:
  const SessionDocument* pendingDoc_ = nullptr;  // the window's document (outlives the panel)
  std::shared_ptr<const widgets::SceneSnapshot> pendingSnapshot_;
  bool stale_ = false;
  AdvisorLimits limits() const;
  // What the steps and texts need besides the advisor's answer (taken on the GUI thread).
  struct Context {
    AdvisorInput in;
    size_t flagged = 0;
    bool solved = false, exported = false, hasTarget = false, cameraKnown = false;
    QString setup, target, camera, degenerateReason;
  };
  void apply(const Context& c, const CoverageReport& cov);
  int generation_ = 0;
  QListWidget* steps_;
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
