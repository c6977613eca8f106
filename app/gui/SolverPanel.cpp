#include "gui/SolverPanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QTableWidget>
#include <QVBoxLayout>

namespace hew::gui {

namespace {
constexpr int kMethodCount = 7;
const handeye::Method kMethods[kMethodCount] = {
    handeye::Method::TsaiLenzWeighted, handeye::Method::QuaternionWeighted,
    handeye::Method::Nonlinear,        handeye::Method::MaximumLikelihood,
    handeye::Method::TsaiLenz,         handeye::Method::Quaternion,
    handeye::Method::NonlinearReduced};
const handeye::MotionSet kMotionSets[4] = {handeye::MotionSet::Auto, handeye::MotionSet::First,
                                           handeye::MotionSet::Consecutive,
                                           handeye::MotionSet::AllPairs};
QString methodTip(handeye::Method m) {
  switch (m) {
    case handeye::Method::TsaiLenzWeighted:
      return QObject::tr(
          "Tsai–Lenz closed form (eq. 2.40), each motion weighted by the "
          "precision of its rotation axis");
    case handeye::Method::QuaternionWeighted:
      return QObject::tr(
          "Unit-quaternion closed form (eq. 2.41), weighted likewise (as OpenCV's "
          "Horaud)");
    case handeye::Method::Nonlinear:
      return QObject::tr(
          "Rotation and translation together by nonlinear least squares "
          "(eq. 2.43)");
    case handeye::Method::MaximumLikelihood:
      return QObject::tr(
          "Errors in variables over the robot and camera poses, weighted by "
          "their estimated noise; its 1σ is checked by Monte-Carlo");
    case handeye::Method::TsaiLenz:
      return QObject::tr(
          "Eq. 2.40 as printed, every motion weighted equally (for the thesis' "
          "studies)");
    case handeye::Method::Quaternion:
      return QObject::tr("Eq. 2.41 as printed, every motion weighted equally");
    case handeye::Method::NonlinearReduced:
      return QObject::tr(
          "The nonlinear objective summed exactly into 12 residuals (cf. eq. "
          "2.44): the same answer, faster on many motions");
  }
  return {};
}

}  // namespace

SolverPanel::SolverPanel(QWidget* parent) : QWidget(parent) {
  setObjectName("solverPanel");
  auto* layout = new QVBoxLayout(this);
  auto* form = new QFormLayout;
  setup_ = new QComboBox;
  setup_->setObjectName("setupCombo");
  setup_->addItems({tr("eye-in-hand (camera on the gripper)"),
                    tr("eye-to-hand (camera fixed, target on the gripper)")});
  setup_->setToolTip(
      tr("Eye-in-hand: the camera rides on the flange and sees a fixed target "
         "(X = gripper_from_camera). Eye-to-hand: the camera is fixed and the "
         "target rides on the flange (X = base_from_camera)."));
  form->addRow(tr("Setup"), setup_);
  motions_ = new QComboBox;
  motions_->setObjectName("motionSetCombo");
  motions_->addItems({tr("auto"), tr("first (eq. 2.9)"), tr("consecutive"), tr("all pairs")});
  motions_->setToolTip(
      tr("Which pairs of samples make the motions A, B of AX = XB: auto (all "
         "pairs up to 40 samples, consecutive beyond), the motions from the "
         "first sample (eq. 2.9), consecutive samples, or all pairs"));
  form->addRow(tr("Motions"), motions_);
  auto* methodsBox = new QGridLayout;
  const char* labels[kMethodCount] = {"Tsai–Lenz, weighted (2.40)", "quaternion, weighted (2.41)",
                                      "nonlinear (2.43)",           "maximum likelihood",
                                      "Tsai–Lenz, unweighted",      "quaternion, unweighted",
                                      "nonlinear, exact reduced"};
  for (int i = 0; i < kMethodCount; ++i) {
    methods_[i] = new QCheckBox(tr(labels[i]));
    methods_[i]->setObjectName(QString("method_%1").arg(handeye::methodName(kMethods[i])));
    methods_[i]->setToolTip(methodTip(kMethods[i]));
    methodsBox->addWidget(methods_[i], i / 2, i % 2);
    connect(methods_[i], &QCheckBox::toggled, this, [this] { emitEdit(tr("Change methods")); });
  }
  auto* methodsWidget = new QWidget;
  methodsWidget->setLayout(methodsBox);
  methodsBox->setContentsMargins(0, 0, 0, 0);
  form->addRow(tr("Methods"), methodsWidget);
  maxRot_ = new QDoubleSpinBox;
  maxRot_->setObjectName("maxRotation");
  maxRot_->setRange(0.0, 45);
  maxRot_->setSpecialValueText(tr("none (3σ test)"));
  maxRot_->setToolTip(
      tr("Flag a sample the other samples predict farther than this. "
         "None: only the statistical test (3σ of the estimated noise)."));
  maxRot_->setDecimals(3);
  maxRot_->setSingleStep(0.05);
  maxRot_->setSuffix(" °");
  maxTrans_ = new QDoubleSpinBox;
  maxTrans_->setObjectName("maxTranslation");
  maxTrans_->setRange(0.0, 500);
  maxTrans_->setSpecialValueText(tr("none (3σ test)"));
  maxTrans_->setToolTip(maxRot_->toolTip());
  maxTrans_->setDecimals(2);
  maxTrans_->setSingleStep(0.1);
  maxTrans_->setSuffix(" mm");
  form->addRow(tr("Rotation tolerance"), maxRot_);
  form->addRow(tr("Translation tolerance"), maxTrans_);
  rejectOutliers_ = new QCheckBox(tr("Exclude outliers automatically (beyond 3σ, listed)"));
  rejectOutliers_->setObjectName("rejectOutliers");
  rejectOutliers_->setToolTip(
      tr("Leave out, and list with the reason, the samples that break "
         "the screw invariants or fail the 3σ test against the others; "
         "Edit ▸ Keep Selected Samples brings one back"));
  form->addRow(QString(), rejectOutliers_);
  connect(rejectOutliers_, &QCheckBox::toggled, this,
          [this] { emitEdit(tr("Change outlier rejection")); });
  layout->addLayout(form);
  connect(setup_, &QComboBox::currentIndexChanged, this, [this] { emitEdit(tr("Change setup")); });
  connect(motions_, &QComboBox::currentIndexChanged, this,
          [this] { emitEdit(tr("Change motion set")); });
  connect(maxRot_, &QDoubleSpinBox::valueChanged, this,
          [this] { emitEdit(tr("Change thresholds")); });
  connect(maxTrans_, &QDoubleSpinBox::valueChanged, this,
          [this] { emitEdit(tr("Change thresholds")); });

  auto* buttons = new QHBoxLayout;
  solve_ = new QPushButton(tr("Solve (F5)"));
  solve_->setObjectName("solveButton");
  cancel_ = new QPushButton(tr("Cancel"));
  cancel_->setObjectName("cancelButton");
  cancel_->setToolTip(tr("Stop the running solve (Esc); the session stays as it was"));
  solve_->setToolTip(
      tr("Solve with every ticked method in a worker (F5); the recommended "
         "result is the best leave-one-out predictor"));
  cancel_->setEnabled(false);
  buttons->addWidget(solve_);
  buttons->addWidget(cancel_);
  layout->addLayout(buttons);
  connect(solve_, &QPushButton::clicked, this, &SolverPanel::solveRequested);
  connect(cancel_, &QPushButton::clicked, this, &SolverPanel::cancelRequested);

  status_ = new QLabel;
  status_->setWordWrap(true);
  status_->setObjectName("solverStatus");
  layout->addWidget(status_);
  table_ = new QTableWidget(0, 9);
  table_->setObjectName("comparisonTable");
  table_->setHorizontalHeaderLabels(
      {tr("Method"), tr("Status"), tr("Predicted (°)"), tr("Predicted (mm)"), tr("Rot. RMS (°)"),
       tr("Trans. RMS (mm)"), tr("1σ rot. (°)"), tr("1σ trans. (mm)"), tr("Time (ms)")});
  table_->setToolTip(
      tr("Predicted: mean error predicting each sample from the others "
         "(leave-one-out); the recommended method predicts best."));
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->verticalHeader()->hide();
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  layout->addWidget(table_, 1);
  connect(table_, &QTableWidget::currentCellChanged, this, [this](int row, int, int, int) {
    if (!updating_ && row >= 0) emit methodChosen(row);
  });
}

SolverSettings SolverPanel::collect() const {
  SolverSettings s = current_;
  s.setup = setup_->currentIndex() == 1 ? handeye::Setup::EyeToHand : handeye::Setup::EyeInHand;
  s.calibration.motions = kMotionSets[std::max(0, motions_->currentIndex())];
  s.calibration.methods.clear();
  for (int i = 0; i < kMethodCount; ++i)
    if (methods_[i]->isChecked()) s.calibration.methods.push_back(kMethods[i]);
  s.calibration.maxRotationResidualDeg = maxRot_->value();
  s.calibration.maxTranslationResidualMm = maxTrans_->value();
  s.calibration.rejectOutliers = rejectOutliers_->isChecked();
  return s;
}

void SolverPanel::emitEdit(const QString& what) {
  if (updating_) return;  // re-entrancy guard: setFrom() must not echo back as an edit
  const SolverSettings s = collect();
  if (s == current_) return;
  emit settingsEdited(s, what);
}

void SolverPanel::setFrom(const SessionDocument& doc) {
  updating_ = true;
  current_ = doc.settings();
  setup_->setCurrentIndex(current_.setup == handeye::Setup::EyeToHand ? 1 : 0);
  for (int i = 0; i < 4; ++i)
    if (kMotionSets[i] == current_.calibration.motions) motions_->setCurrentIndex(i);
  for (int i = 0; i < kMethodCount; ++i)
    methods_[i]->setChecked(std::find(current_.calibration.methods.begin(),
                                      current_.calibration.methods.end(),
                                      kMethods[i]) != current_.calibration.methods.end());
  maxRot_->setValue(current_.calibration.maxRotationResidualDeg);
  maxTrans_->setValue(current_.calibration.maxTranslationResidualMm);
  rejectOutliers_->setChecked(current_.calibration.rejectOutliers);
  table_->setRowCount(0);
  if (const handeye::HandEyeReport* r = doc.report()) {
    table_->setRowCount(static_cast<int>(r->results.size()));
    const int shown = doc.displayedMethod() >= 0 ? doc.displayedMethod() : r->selected;
    for (size_t i = 0; i < r->results.size(); ++i) {
      const auto& m = r->results[i];
      const int row = static_cast<int>(i);
      auto set = [&](int col, const QString& text) {
        auto* item = new QTableWidgetItem(text);
        if (col >= 2) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        table_->setItem(row, col, item);
      };
      set(0, QString(handeye::methodName(m.method)) +
                 (row == r->selected ? tr("  (recommended)") : QString()));
      set(1, m.ok ? tr("ok") : QString::fromStdString(m.error));
      const bool p = m.ok && m.prediction.available;
      set(2, p ? QString::number(m.prediction.rotationDegMean, 'f', 4) : "–");
      set(3, p ? QString::number(m.prediction.translationMMean * 1000, 'f', 3) : "–");
      set(4, m.ok ? QString::number(m.spread.rotationDegRms, 'f', 4) : "–");
      set(5, m.ok ? QString::number(m.spread.translationMRms * 1000, 'f', 3) : "–");
      set(6, m.uncertainty.available ? QString::number(m.uncertainty.rotationDeg, 'f', 4) : "–");
      set(7, m.uncertainty.available ? QString::number(m.uncertainty.translationM * 1000, 'f', 3)
                                     : "–");
      set(8, QString::number(m.timeUs / 1000.0, 'f', 2));
    }
    if (shown >= 0) table_->selectRow(shown);
    QString text = tr("%1 samples, %2 motions (%3).")
                       .arg(r->diagnostics.sampleCount)
                       .arg(r->diagnostics.motionCount)
                       .arg(QString::fromStdString(r->diagnostics.motionSet));
    if (!r->noise.text.empty())
      text += " " + tr("Noise: %1.").arg(QString::fromStdString(r->noise.text));
    if (doc.result() && !doc.result()->outliers.empty()) {
      QStringList ids;
      for (const auto& o : doc.result()->outliers) ids << QString::fromStdString(o.id);
      text += " " + tr("Excluded automatically: %1 (see the sample table; Keep sample to use it).")
                        .arg(ids.join(", "));
    }
    if (!r->diagnostics.warnings.empty())
      text += " " + QString::fromStdString(r->diagnostics.warnings.front());
    status_->setText(text);
  } else {
    status_->setText(doc.samples().empty() ? tr("Open a session to solve.")
                                           : tr("Not solved: press Solve (F5)."));
  }
  updating_ = false;
}

void SolverPanel::setRunning(bool running) {
  solve_->setEnabled(!running);
  cancel_->setEnabled(running);
}

}  // namespace hew::gui
