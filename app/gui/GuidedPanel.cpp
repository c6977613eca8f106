#include "gui/GuidedPanel.h"

#include "gui/AxisCoverageWidget.h"
#include "gui/SampleTableModel.h"

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QListWidget>
#include <QVBoxLayout>

namespace hew::gui {

GuidedPanel::GuidedPanel(QWidget* parent) : QWidget(parent) {
  setObjectName("guidedPanel");
  auto* layout = new QVBoxLayout(this);
  steps_ = new QListWidget;
  steps_->setObjectName("guidedSteps");
  steps_->setMaximumHeight(150);
  layout->addWidget(steps_);
  auto* collect = new QGroupBox(tr("What the samples constrain"));
  auto* cl = new QVBoxLayout(collect);
  coverage_ = new AxisCoverageWidget;
  cl->addWidget(coverage_);
  metrics_ = new QLabel;
  metrics_->setWordWrap(true);
  cl->addWidget(metrics_);
  suggestion_ = new QLabel;
  suggestion_->setObjectName("nextPose");
  suggestion_->setWordWrap(true);
  suggestion_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  suggestion_->setStyleSheet("QLabel { background: #fff4e0; border: 1px solid #f0a030; padding: 4px; }");
  cl->addWidget(suggestion_);
  layout->addWidget(collect);
  auto* lim = new QGroupBox(tr("Limits for the suggested pose"));
  auto* form = new QFormLayout(lim);
  auto spin = [&](double lo, double hi, double v, const QString& suffix) {
    auto* s = new QDoubleSpinBox;
    s->setRange(lo, hi);
    s->setValue(v);
    s->setSuffix(suffix);
    connect(s, &QDoubleSpinBox::valueChanged, this, &GuidedPanel::limitsChanged);
    return s;
  };
  const AdvisorLimits d;
  maxTilt_ = spin(5, 85, d.maxTiltDeg, " °");
  maxMove_ = spin(2, 120, d.maxMoveDeg, " °");
  maxHeight_ = spin(0.05, 5, d.maxHeightM, " m");
  maxRadius_ = spin(0.05, 5, d.maxRadiusM, " m");
  form->addRow(tr("Max board tilt"), maxTilt_);
  form->addRow(tr("Max rotation per move"), maxMove_);
  form->addRow(tr("Max gripper height"), maxHeight_);
  form->addRow(tr("Max gripper reach"), maxRadius_);
  layout->addWidget(lim);
  layout->addWidget(new QLabel(tr("Samples to re-take (double-click to select):")));
  retake_ = new QListWidget;
  retake_->setObjectName("retakeList");
  layout->addWidget(retake_, 1);
  connect(retake_, &QListWidget::itemDoubleClicked, this, [this](QListWidgetItem* item) {
    const int row = retake_->row(item);
    if (row >= 0 && row < static_cast<int>(retakeIndex_.size())) emit retakeSampleActivated(retakeIndex_[static_cast<size_t>(row)]);
  });
}

AdvisorLimits GuidedPanel::limits() const {
  AdvisorLimits l;
  l.maxTiltDeg = maxTilt_->value();
  l.maxMoveDeg = maxMove_->value();
  l.maxHeightM = maxHeight_->value();
  l.maxRadiusM = maxRadius_->value();
  return l;
}

QString GuidedPanel::suggestionText() const { return suggestion_->text(); }

void GuidedPanel::showEvent(QShowEvent* e) {
  QWidget::showEvent(e);
  if (stale_ && pendingDoc_ != nullptr) setFrom(*pendingDoc_, pendingSnapshot_);
}

void GuidedPanel::setFrom(const WorkbenchDocument& doc, std::shared_ptr<const widgets::SceneSnapshot> shared) {
  if (!shared) return;
  const widgets::SceneSnapshot& snap = *shared;
  // The advisor searches hundreds of candidate moves: only while the panel is on screen.
  pendingDoc_ = &doc;
  if (!isVisible()) {
    pendingSnapshot_ = std::move(shared);
    stale_ = true;
    return;
  }
  stale_ = false;
  AdvisorInput in;
  for (const auto& s : doc.samples())
    if (!s.excluded && !s.rejected) in.samples.push_back(s.pose);
  in.camera = doc.camera();
  in.target = doc.target();
  in.limits = limits();
  const auto& report = doc.report();
  const handeye::MethodResult* result = nullptr;
  if (report && report->selected >= 0) result = &report->results[static_cast<size_t>(report->selected)];
  if (result && result->ok && doc.settings().setup == handeye::Setup::EyeInHand) {
    in.gripperFromCamera = result->gripperFromCamera;
    for (const auto& r : report->results)
      if (r.ok && r.uncertainty.available) in.currentRotationSigmaDeg = r.uncertainty.rotationDeg;
  }
  const CoverageReport cov = adviseNextPose(in);
  coverage_->setAxes(cov.axes, cov.anglesDeg, cov.next.found, cov.next.axisInCamera);

  size_t flagged = 0;
  retake_->clear();
  retakeIndex_.clear();
  for (size_t i = 0; i < snap.samples.size(); ++i) {
    const auto& s = snap.samples[i];
    if (s.state != widgets::SampleState::OverThreshold && s.state != widgets::SampleState::Inconsistent) continue;
    ++flagged;
    auto* item = new QListWidgetItem(SampleTableModel::stateIcon(s.state),
                                     QString::fromStdString(s.id + ": " + s.reason));
    retake_->addItem(item);
    retakeIndex_.push_back(static_cast<int>(i));
  }

  // Steps and the current one.
  const bool enoughAxes = cov.axes.size() >= 2 && cov.singularValues.minCoeff() > 0.05;
  const bool solved = report.has_value() && report->selected >= 0;
  const bool verified = solved && flagged == 0;
  const bool exported = solved && !doc.isModified() && !doc.filePath().isEmpty();
  struct Step {
    QString name;
    bool done;
    QString detail;
  };
  const Step steps[] = {
      {tr("Setup"), true, QString(handeye::setupName(doc.settings().setup))},
      {tr("Target"), true, tr("%1, %2×%3, %4 mm").arg(QString::fromStdString(doc.target().type)).arg(doc.target().cols)
                               .arg(doc.target().rows).arg(doc.target().squareM * 1000, 0, 'f', 1)},
      {tr("Intrinsics"), doc.camera().known, tr("fx %1 px (nominal unless imported)").arg(doc.camera().fx, 0, 'f', 0)},
      {tr("Collect samples"), enoughAxes, tr("%1 samples, %2 motions with an axis").arg(in.samples.size()).arg(cov.axes.size())},
      {tr("Solve"), solved, solved ? tr("done") : tr("F5")},
      {tr("Verify"), verified, solved ? tr("%1 sample(s) to re-take").arg(flagged) : QString()},
      {tr("Export"), exported, tr("save and export the result")}};
  steps_->clear();
  currentStep_ = 6;
  for (int i = 0; i < 7; ++i)
    if (!steps[i].done) {
      currentStep_ = i;
      break;
    }
  for (int i = 0; i < 7; ++i) {
    auto* item = new QListWidgetItem(QString("%1 %2. %3 — %4").arg(steps[i].done ? "✔" : (i == currentStep_ ? "➜" : "○"))
                                         .arg(i + 1).arg(steps[i].name, steps[i].detail));
    QFont f = item->font();
    f.setBold(i == currentStep_);
    item->setFont(f);
    steps_->addItem(item);
  }

  QString m;
  if (!cov.anglesDeg.empty()) {
    auto angles = cov.anglesDeg;
    std::sort(angles.begin(), angles.end());
    m += tr("Rotation angles of consecutive motions: min %1°, median %2°, max %3°. ")
             .arg(angles.front(), 0, 'f', 1).arg(angles[angles.size() / 2], 0, 'f', 1).arg(angles.back(), 0, 'f', 1);
  }
  m += tr("Singular values of the stacked axes: %1, %2, %3 (the smallest is 0 when all axes are parallel). ")
           .arg(cov.singularValues(0), 0, 'f', 3).arg(cov.singularValues(1), 0, 'f', 3).arg(cov.singularValues(2), 0, 'f', 3);
  m += tr("Usable board distance for these intrinsics: %1–%2 m. ").arg(cov.minDistanceM, 0, 'f', 2).arg(cov.maxDistanceM, 0, 'f', 2);
  if (in.currentRotationSigmaDeg > 0) m += tr("1σ of X now: %1°.").arg(in.currentRotationSigmaDeg, 0, 'f', 4);
  if (report && report->diagnostics.degenerate)
    m += "<br><b style='color:#c00000'>" + QString::fromStdString(report->diagnostics.degenerateReason).toHtmlEscaped() + "</b>";
  metrics_->setText(m);
  suggestion_->setText(QString::fromStdString(cov.next.message));
}

}  // namespace hew::gui
