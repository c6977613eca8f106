#include "gui/GuidedPanel.h"

#include "gui/AxisCoverageWidget.h"
#include "gui/SampleTableModel.h"
#include "gui/SuggestionText.h"
#include "session/RobotPoseTarget.h"

#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QListWidget>
#include <QPointer>
#include <QSettings>
#include <QTimer>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

namespace hew::gui {

GuidedPanel::GuidedPanel(QWidget* parent) : QWidget(parent) {
  setObjectName("guidedPanel");
  auto* layout = new QVBoxLayout(this);
  steps_ = new QListWidget;
  steps_->setObjectName("guidedSteps");
  // Every step whole, wrapped to the dock's width (the list is as tall as its lines: the
  // panel scrolls, not the list).
  steps_->setWordWrap(true);
  steps_->setResizeMode(QListView::Adjust);
  steps_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  steps_->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  steps_->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
  steps_->installEventFilter(this);
  layout->addWidget(steps_);
  // The next pose right under the steps: in view without scrolling in a narrow, short dock.
  suggestion_ = new QLabel;
  suggestion_->setObjectName("nextPose");
  suggestion_->setWordWrap(true);
  suggestion_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  suggestion_->setStyleSheet(
      "QLabel { background: #fff4e0; border: 1px solid #f0a030; padding: 4px; }");
  layout->addWidget(suggestion_);
  auto* collect = new QGroupBox(tr("What the samples constrain"));
  auto* cl = new QVBoxLayout(collect);
  coverage_ = new AxisCoverageWidget;
  cl->addWidget(coverage_);
  metrics_ = new QLabel;
  metrics_->setWordWrap(true);
  cl->addWidget(metrics_);
  layout->addWidget(collect);
  auto* lim = new QGroupBox(tr("Limits for the suggested pose"));
  auto* form = new QFormLayout(lim);
  form->setRowWrapPolicy(QFormLayout::WrapLongRows);  // a narrow dock: labels above the fields
  auto spin = [&](double lo, double hi, double v, const QString& suffix) {
    auto* s = new QDoubleSpinBox;
    s->setRange(lo, hi);
    s->setValue(v);
    s->setSuffix(suffix);
    connect(s, &QDoubleSpinBox::valueChanged, this, &GuidedPanel::limitsChanged);
    return s;
  };
  const acquisition::AdvisorLimits d = jobs::GuidedAcquisitionOptions{}.limits;
  maxTilt_ = spin(5, 85, d.maxTiltDeg, " °");
  maxMove_ = spin(2, 120, d.maxMoveDeg, " °");
  maxHeight_ = spin(0.05, 5, d.maxHeightM, " m");
  maxRadius_ = spin(0.05, 5, d.maxRadiusM, " m");
  form->addRow(tr("Max board tilt"), maxTilt_);
  form->addRow(tr("Max rotation per move"), maxMove_);
  form->addRow(tr("Max gripper height"), maxHeight_);
  form->addRow(tr("Max gripper reach"), maxRadius_);
  convention_ = new QComboBox;
  convention_->setObjectName("robotConvention");
  convention_->addItem(tr("base_from_gripper (mm, roll pitch yaw)"), QString());
  convention_->addItem(tr("UR (x y z rx ry rz)"), QStringLiteral("ur"));
  convention_->addItem(tr("KUKA (X Y Z A B C)"), QStringLiteral("kuka"));
  convention_->addItem(tr("FANUC (X Y Z W P R)"), QStringLiteral("fanuc"));
  convention_->addItem(tr("ABB (robtarget)"), QStringLiteral("abb"));
  convention_->addItem(tr("Franka (O_T_EE)"), QStringLiteral("franka"));
  convention_->setToolTip(
      tr("How the suggested pose is written: the numbers your robot's "
         "controller takes for the target (its own convention)"));
  convention_->setCurrentIndex(
      std::max(0, convention_->findData(QSettings().value("guided/robotConvention").toString())));
  connect(convention_, &QComboBox::currentIndexChanged, this, [this] {
    QSettings().setValue("guided/robotConvention", robotConvention());
    emit limitsChanged();
  });
  // Its items are long: the box takes the dock's width, not the longest item's.
  convention_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  convention_->setMinimumContentsLength(10);
  form->addRow(tr("Robot convention"), convention_);
  maxTilt_->setToolTip(tr("The board is not shown more obliquely than this to the camera"));
  maxMove_->setToolTip(tr("No suggested move rotates the gripper by more than this"));
  maxHeight_->setToolTip(tr("The gripper stays below this height above the robot base"));
  maxRadius_->setToolTip(tr("The gripper stays within this distance of the base axis"));
  layout->addWidget(lim);
  auto* retakeTitle = new QLabel(tr("Samples to re-take (double-click to select):"));
  retakeTitle->setWordWrap(true);
  layout->addWidget(retakeTitle);
  retake_ = new QListWidget;
  retake_->setObjectName("retakeList");
  layout->addWidget(retake_, 1);
  connect(retake_, &QListWidget::itemDoubleClicked, this, [this](QListWidgetItem* item) {
    const int row = retake_->row(item);
    if (row >= 0 && row < static_cast<int>(retakeIndex_.size()))
      emit retakeSampleActivated(retakeIndex_[static_cast<size_t>(row)]);
  });
}

QString GuidedPanel::robotConvention() const { return convention_->currentData().toString(); }

jobs::GuidedAcquisitionOptions GuidedPanel::options() const {
  jobs::GuidedAcquisitionOptions o;
  o.limits.maxTiltDeg = maxTilt_->value();
  o.limits.maxMoveDeg = maxMove_->value();
  o.limits.maxHeightM = maxHeight_->value();
  o.limits.maxRadiusM = maxRadius_->value();
  // The lower tilt bound stays below the upper one the user may lower.
  o.limits.minTiltDeg = std::min(o.limits.minTiltDeg, 0.5 * o.limits.maxTiltDeg);
  return o;
}

void GuidedPanel::setSuggestionShownElsewhere(bool elsewhere) {
  if (elsewhere == suggestionElsewhere_) return;
  suggestionElsewhere_ = elsewhere;
  showSuggestion();
}

void GuidedPanel::showSuggestion() {
  suggestion_->setText(suggestionElsewhere_
                           ? tr("Next pose: in the Live acquisition panel, with the distance to "
                                "go from where the robot is.")
                           : suggestionText_);
}

bool GuidedPanel::eventFilter(QObject* watched, QEvent* e) {
  if (watched == steps_ && e->type() == QEvent::Resize)
    QTimer::singleShot(0, this, [this] { fitSteps(); });
  return QWidget::eventFilter(watched, e);
}

// The list's height: its rows at the viewport's width, so that no step is cut off.
void GuidedPanel::fitSteps() {
  steps_->doItemsLayout();
  int bottom = 0;
  for (int i = 0; i < steps_->count(); ++i)
    bottom = std::max(bottom, steps_->visualItemRect(steps_->item(i)).bottom() + 1);
  const int h = std::max(24, bottom + 2 * steps_->frameWidth() + 2);
  if (steps_->height() != h) steps_->setFixedHeight(h);
}

void GuidedPanel::showEvent(QShowEvent* e) {
  QWidget::showEvent(e);
  if (stale_ && pendingDoc_ != nullptr) setFrom(*pendingDoc_, pendingSnapshot_);
}

void GuidedPanel::setFrom(const SessionDocument& doc,
                          std::shared_ptr<const widgets::SceneSnapshot> shared) {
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
  // The advisor searches hundreds of candidate moves: in a worker; the newest request wins.
  Context c;
  c.in = jobs::guidedInput(doc.session());
  listRetakes(c.in.retakes, snap);
  const handeye::HandEyeReport* report = doc.report();
  c.solved = report != nullptr && report->selected >= 0;
  c.exported =
      c.solved && !doc.isModified() && !doc.filePath().isEmpty() && !doc.exportedTo().isEmpty();
  c.exportedTo = doc.exportedTo();
  c.setup = handeye::setupName(doc.session().setup);
  c.hasTarget = doc.session().target.has_value();
  c.target = c.hasTarget ? tr("%1, %2×%3, %4 mm")
                               .arg(QString::fromStdString(snap.target.type))
                               .arg(snap.target.cols)
                               .arg(snap.target.rows)
                               .arg(snap.target.squareM * 1000, 0, 'f', 1)
                         : tr("none set (a 9×6 / 25 mm chessboard is assumed for the drawings)");
  c.cameraKnown = snap.cameraKnown;
  // A file by its name only: the list is narrow, the Intrinsics panel shows the path.
  QString source = snap.cameraKnown ? QString::fromStdString(doc.session().camera->source) : "";
  if (source.startsWith("file:")) source = QFileInfo(source.mid(5)).fileName();
  c.camera = snap.cameraKnown ? tr("fx %1 px, from %2").arg(snap.camera.fx, 0, 'f', 1).arg(source)
                              : tr("none: load or calibrate them in the Intrinsics panel");
  if (report != nullptr && report->diagnostics.degenerate)
    c.degenerateReason = QString::fromStdString(report->diagnostics.degenerateReason);
  const int generation = ++generation_;
  QPointer<GuidedPanel> self(this);
  // The continuation's context is the application, not this panel: Qt 6.4 posts it from
  // the pool thread, and a panel destroyed meanwhile (its window closed) left a dangling
  // receiver in the GUI thread's event queue (a crash seen in MainWindowTest). `self` is
  // checked on the GUI thread.
  (void)QtConcurrent::run([in = c.in, policy = jobs::GuidedAcquisition(options())] {
    return policy.propose(in);
  }).then(QCoreApplication::instance(), [self, generation, c](const jobs::Proposal& p) {
    if (!self || generation != self->generation_) return;
    self->applied_ = generation;
    self->proposal_ = p;
    self->apply(c, p);
    emit self->adviceUpdated();
  });
}

// The retake list is the assessment's (core/session), in its order.
void GuidedPanel::listRetakes(const std::vector<jobs::Retake>& retakes,
                              const widgets::SceneSnapshot& snap) {
  retake_->clear();
  retakeIndex_.clear();
  for (const jobs::Retake& r : retakes) {
    const widgets::SampleState state = r.index < snap.samples.size()
                                           ? snap.samples[r.index].state
                                           : widgets::SampleState::OverThreshold;
    retake_->addItem(new QListWidgetItem(SampleTableModel::stateIcon(state),
                                         QString::fromStdString(r.id + ": " + r.reason)));
    retakeIndex_.push_back(static_cast<int>(r.index));
  }
}

void GuidedPanel::apply(const Context& c, const jobs::Proposal& p) {
  const jobs::GuidedInput& in = c.in;
  const acquisition::CoverageReport& cov = p.coverage;
  const size_t flagged = in.retakes.size();
  coverage_->setAxes(cov.axes, cov.anglesDeg, cov.next.found, cov.next.axisInCamera);

  // Steps and the current one.
  const bool enoughAxes = cov.axes.size() >= 2 && cov.singularValues.minCoeff() > 0.05;
  const bool verified = c.solved && flagged == 0;
  struct Step {
    QString name;
    bool done;
    QString detail;
  };
  const Step steps[] = {
      {tr("Setup"), true, c.setup},
      {tr("Target"), c.hasTarget, c.target},
      {tr("Intrinsics"), c.cameraKnown, c.camera},
      {tr("Collect samples"), enoughAxes,
       tr("%1 samples, %2 motions with an axis").arg(in.views.size()).arg(cov.axes.size())},
      {tr("Solve"), c.solved, c.solved ? tr("done") : tr("F5")},
      {tr("Verify"), verified, c.solved ? tr("%1 sample(s) to re-take").arg(flagged) : QString()},
      {tr("Export"), c.exported,
       c.exported ? c.exportedTo : tr("save, then File ▸ Export… (ROS 2, URDF, OpenCV, …)")}};
  steps_->clear();
  currentStep_ = 6;
  for (int i = 0; i < 7; ++i)
    if (!steps[i].done) {
      currentStep_ = i;
      break;
    }
  for (int i = 0; i < 7; ++i) {
    auto* item = new QListWidgetItem(QString("%1 %2. %3 — %4")
                                         .arg(steps[i].done ? "✔" : (i == currentStep_ ? "➜" : "○"))
                                         .arg(i + 1)
                                         .arg(steps[i].name, steps[i].detail));
    QFont f = item->font();
    f.setBold(i == currentStep_);
    item->setFont(f);
    steps_->addItem(item);
  }
  fitSteps();

  QString m;
  if (!cov.anglesDeg.empty()) {
    auto angles = cov.anglesDeg;
    std::sort(angles.begin(), angles.end());
    m += tr("Rotation angles of consecutive motions: min %1°, median %2°, max %3°. ")
             .arg(angles.front(), 0, 'f', 1)
             .arg(angles[angles.size() / 2], 0, 'f', 1)
             .arg(angles.back(), 0, 'f', 1);
  }
  m += tr("Singular values of the stacked axes: %1, %2, %3 (the smallest is 0 when all axes are "
          "parallel). ")
           .arg(cov.singularValues(0), 0, 'f', 3)
           .arg(cov.singularValues(1), 0, 'f', 3)
           .arg(cov.singularValues(2), 0, 'f', 3);
  m += tr("Usable board distance for these intrinsics: %1–%2 m. ")
           .arg(cov.minDistanceM, 0, 'f', 2)
           .arg(cov.maxDistanceM, 0, 'f', 2);
  if (in.rotationSigmaDeg > 0) m += tr("1σ of X now: %1°.").arg(in.rotationSigmaDeg, 0, 'f', 4);
  if (!c.degenerateReason.isEmpty())
    m += "<br><b style='color:#c00000'>" + c.degenerateReason.toHtmlEscaped() + "</b>";
  metrics_->setText(m);
  // The move from the last sample's pose: where the robot stands after taking it.
  SuggestionContext where;
  if (!in.views.empty()) where.baseFromGripperNow = in.views.back().baseFromGripper;
  where.convention = robotConvention();
  where.rotationSigmaNowDeg = in.rotationSigmaDeg;
  suggestionText_ = gui::suggestionText(p, where);
  showSuggestion();
}

}  // namespace hew::gui
