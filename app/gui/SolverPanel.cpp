#include "gui/SolverPanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QTableWidget>
#include <QVBoxLayout>

namespace hew::gui {

namespace {
const handeye::Method kMethods[4] = {handeye::Method::TsaiLenz, handeye::Method::Quaternion,
                                     handeye::Method::Nonlinear, handeye::Method::NonlinearReduced};
const handeye::MotionSet kMotionSets[4] = {handeye::MotionSet::Auto, handeye::MotionSet::First,
                                           handeye::MotionSet::Consecutive,
                                           handeye::MotionSet::AllPairs};
}  // namespace

SolverPanel::SolverPanel(QWidget* parent) : QWidget(parent) {
  setObjectName("solverPanel");
  auto* layout = new QVBoxLayout(this);
  auto* form = new QFormLayout;
  setup_ = new QComboBox;
  setup_->setObjectName("setupCombo");
  setup_->addItems({tr("eye-in-hand (camera on the gripper)"),
                    tr("eye-to-hand (camera fixed, target on the gripper)")});
  form->addRow(tr("Setup"), setup_);
  motions_ = new QComboBox;
  motions_->setObjectName("motionSetCombo");
  motions_->addItems({tr("auto"), tr("first (eq. 2.9)"), tr("consecutive"), tr("all pairs")});
  form->addRow(tr("Motions"), motions_);
  auto* methodsBox = new QHBoxLayout;
  const char* labels[4] = {"Tsai–Lenz (2.40)", "quaternion (2.41)", "nonlinear (2.43)",
                           "nonlinear, exact reduced (2.43)"};
  for (int i = 0; i < 4; ++i) {
    methods_[i] = new QCheckBox(tr(labels[i]));
    methods_[i]->setObjectName(QString("method_%1").arg(handeye::methodName(kMethods[i])));
    methodsBox->addWidget(methods_[i]);
    connect(methods_[i], &QCheckBox::toggled, this, [this] { emitEdit(tr("Change methods")); });
  }
  auto* methodsWidget = new QWidget;
  methodsWidget->setLayout(methodsBox);
  methodsBox->setContentsMargins(0, 0, 0, 0);
  form->addRow(tr("Methods"), methodsWidget);
  maxRot_ = new QDoubleSpinBox;
  maxRot_->setObjectName("maxRotation");
  maxRot_->setRange(0.001, 45);
  maxRot_->setDecimals(3);
  maxRot_->setSingleStep(0.05);
  maxRot_->setSuffix(" °");
  maxTrans_ = new QDoubleSpinBox;
  maxTrans_->setObjectName("maxTranslation");
  maxTrans_->setRange(0.01, 500);
  maxTrans_->setDecimals(2);
  maxTrans_->setSingleStep(0.1);
  maxTrans_->setSuffix(" mm");
  form->addRow(tr("Max rotation residual"), maxRot_);
  form->addRow(tr("Max translation residual"), maxTrans_);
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
  table_ = new QTableWidget(0, 7);
  table_->setObjectName("comparisonTable");
  table_->setHorizontalHeaderLabels({tr("Method"), tr("Status"), tr("Rot. RMS (°)"),
                                     tr("Trans. RMS (mm)"), tr("1σ rot. (°)"), tr("1σ trans. (mm)"),
                                     tr("Time (ms)")});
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
  for (int i = 0; i < 4; ++i)
    if (methods_[i]->isChecked()) s.calibration.methods.push_back(kMethods[i]);
  s.calibration.maxRotationResidualDeg = maxRot_->value();
  s.calibration.maxTranslationResidualMm = maxTrans_->value();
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
  for (int i = 0; i < 4; ++i)
    methods_[i]->setChecked(std::find(current_.calibration.methods.begin(),
                                      current_.calibration.methods.end(),
                                      kMethods[i]) != current_.calibration.methods.end());
  maxRot_->setValue(current_.calibration.maxRotationResidualDeg);
  maxTrans_->setValue(current_.calibration.maxTranslationResidualMm);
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
      set(2, m.ok ? QString::number(m.spread.rotationDegRms, 'f', 4) : "–");
      set(3, m.ok ? QString::number(m.spread.translationMRms * 1000, 'f', 3) : "–");
      set(4, m.uncertainty.available ? QString::number(m.uncertainty.rotationDeg, 'f', 4) : "–");
      set(5, m.uncertainty.available ? QString::number(m.uncertainty.translationM * 1000, 'f', 3)
                                     : "–");
      set(6, QString::number(m.timeUs / 1000.0, 'f', 2));
    }
    if (shown >= 0) table_->selectRow(shown);
    status_->setText(tr("%1 samples, %2 motions (%3). %4")
                         .arg(r->diagnostics.sampleCount)
                         .arg(r->diagnostics.motionCount)
                         .arg(QString::fromStdString(r->diagnostics.motionSet))
                         .arg(r->diagnostics.warnings.empty()
                                  ? QString()
                                  : QString::fromStdString(r->diagnostics.warnings.front())));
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
