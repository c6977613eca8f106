#include "gui/IntrinsicsPanel.h"

#include "camera/IntrinsicsIo.h"
#include "gui/DocumentCommands.h"
#include "gui/SessionDocument.h"
#include "session/SessionImport.h"

#include <QBoxLayout>
#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>

namespace hew::gui {

bool dialogsEnabled();  // MainWindow.cpp

namespace {

QLabel* valueLabel(const QString& objectName, const QString& tip) {
  auto* l = new QLabel;
  l->setObjectName(objectName);
  l->setTextInteractionFlags(Qt::TextSelectableByMouse);
  l->setWordWrap(true);
  l->setToolTip(tip);
  return l;
}

QString sourceText(const session::CameraInfo& c) {
  const std::string& s = c.source;
  if (s.rfind("file:", 0) == 0)
    return IntrinsicsPanel::tr("file %1").arg(QString::fromStdString(s.substr(5)));
  if (s == "calibrated") return IntrinsicsPanel::tr("calibrated from the session's images");
  if (s == "ground-truth") return IntrinsicsPanel::tr("ground truth of the simulated cell");
  if (s == "given") return IntrinsicsPanel::tr("given with the session");
  return IntrinsicsPanel::tr("%1 (not counted as known)").arg(QString::fromStdString(s));
}

QString coefficientText(const camera::CameraIntrinsics& k) {
  const std::vector<std::string> names = camera::distortionCoefficientNames(k.model);
  QStringList parts;
  for (size_t i = 0; i < k.distortion.size() && i < names.size(); ++i)
    parts << QString("%1\u00a0%2")
                 .arg(QString::fromStdString(names[i]))
                 .arg(k.distortion[i], 0, 'g', 5);
  return parts.isEmpty() ? IntrinsicsPanel::tr("none") : parts.join(", ");
}

}  // namespace

IntrinsicsPanel::IntrinsicsPanel(SessionDocument* doc, QWidget* parent)
    : QWidget(parent), doc_(doc) {
  setObjectName("intrinsicsPanel");
  auto* layout = new QVBoxLayout(this);
  banner_ = new QLabel;
  banner_->setObjectName("intrinsicsBanner");
  banner_->setWordWrap(true);
  banner_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  banner_->setToolTip(tr("What the last load, save or calibration said"));
  banner_->hide();
  layout->addWidget(banner_);
  boxes_ = new QBoxLayout(QBoxLayout::TopToBottom);
  layout->addLayout(boxes_, 1);
  buildCameraBox();
  buildCalibrationBox();
  connect(doc_, &SessionDocument::changed, this, &IntrinsicsPanel::refresh);
  // Another session (opened or new: its undo stack starts empty; a save keeps the stack): a
  // calibration of the previous one's images is not offered for this one.
  connect(doc_, &SessionDocument::fileChanged, this, [this] {
    if (doc_->undoStack()->count() != 0) return;
    ++generation_;
    job_.cancel();
    discardCandidate();
    banner_->hide();
  });
  connect(&job_, &JobRunner::progress, this, [this](int percent, const QString& message) {
    progress_->setValue(percent);
    calibSummary_->setText(message);
  });
  connect(&job_, &JobRunner::finished, this, &IntrinsicsPanel::onCalibrationFinished);
  connect(&job_, &JobRunner::stateChanged, this, [this] { refresh(); });
  discardCandidate();
}

IntrinsicsPanel::~IntrinsicsPanel() = default;

// Side by side when the dock is wide (the right column), one above the other when narrow.
void IntrinsicsPanel::resizeEvent(QResizeEvent* e) {
  QWidget::resizeEvent(e);
  const auto direction = width() >= 500 ? QBoxLayout::LeftToRight : QBoxLayout::TopToBottom;
  if (boxes_->direction() != direction) boxes_->setDirection(direction);
}

void IntrinsicsPanel::buildCameraBox() {
  auto* box = new QGroupBox(tr("Camera"));
  auto* grid = new QGridLayout(box);
  source_ = valueLabel("intrinsicsSource", tr("Where the session's intrinsics come from"));
  size_ = valueLabel("intrinsicsSize", tr("Image size the intrinsics are for (width × height)"));
  focal_ = valueLabel("intrinsicsFocal", tr("Focal lengths fx, fy in pixels (K[0][0], K[1][1])"));
  centre_ =
      valueLabel("intrinsicsCentre", tr("Principal point cx, cy in pixels (K[0][2], K[1][2])"));
  skew_ = valueLabel("intrinsicsSkew", tr("Skew K[0][1] in pixels (0 for almost every camera)"));
  model_ = valueLabel("intrinsicsModel",
                      tr("Distortion model: plumb-bob (k1 k2 p1 p2 k3), rational (k1…k6, p1 p2) or "
                         "fisheye (equidistant, k1…k4), as OpenCV defines them"));
  coefficients_ = valueLabel("intrinsicsCoefficients", tr("Distortion coefficients, OpenCV order"));
  rms_ = valueLabel("intrinsicsRms", tr("RMS reprojection error of the intrinsic calibration"));
  // Six rows (the dock is low on a 1366×768 screen): the short values in pairs, the long ones
  // across the box.
  struct Cell {
    QString name;
    QLabel* value;
    int row, column, span;
  };
  const Cell cells[] = {{tr("Source"), source_, 0, 0, 3}, {tr("fx, fy"), focal_, 1, 0, 3},
                        {tr("cx, cy"), centre_, 2, 0, 3}, {tr("Image"), size_, 3, 0, 1},
                        {tr("Skew"), skew_, 3, 2, 1},     {tr("Model"), model_, 4, 0, 1},
                        {tr("RMS"), rms_, 4, 2, 1},       {tr("Coeff."), coefficients_, 5, 0, 3}};
  for (const Cell& c : cells) {
    auto* l = new QLabel("<b>" + c.name + "</b>");
    l->setToolTip(c.value->toolTip());
    grid->addWidget(l, c.row, c.column, Qt::AlignTop);
    grid->addWidget(c.value, c.row, c.column + 1, 1, c.span, Qt::AlignTop);
  }
  for (QLabel* shortValue : {size_, skew_, model_, rms_}) shortValue->setWordWrap(false);
  grid->setColumnStretch(1, 1);
  grid->setColumnStretch(3, 1);
  // Tight rows: at 1366×768 the dock is about 190 px high, and every value should be in it.
  grid->setVerticalSpacing(1);
  grid->setContentsMargins(6, 2, 6, 2);
  const int r = 6;
  auto* buttons = new QHBoxLayout;
  load_ = new QPushButton(tr("Load…"));
  load_->setObjectName("intrinsicsLoad");
  load_->setToolTip(
      tr("Load the intrinsics from an OpenCV YAML/XML (camera_matrix, "
         "distortion_coefficients), a ROS camera_info YAML or a ViSP camera XML "
         "(undoable)"));
  save_ = new QPushButton(tr("Save…"));
  save_->setObjectName("intrinsicsSave");
  save_->setToolTip(
      tr("Write the session's intrinsics as an OpenCV YAML/XML or a ROS "
         "camera_info YAML"));
  buttons->addWidget(load_);
  buttons->addWidget(save_);
  buttons->addStretch(1);
  grid->addLayout(buttons, r, 0, 1, 4);
  grid->setRowStretch(r + 1, 1);
  boxes_->addWidget(box, 1);
  connect(load_, &QPushButton::clicked, this, [this] {
    if (!dialogsEnabled()) return;
    const QString p = QFileDialog::getOpenFileName(
        this, tr("Load intrinsics"), QString::fromStdString(doc_->sessionDir()),
        tr("Intrinsics (*.yaml *.yml *.xml *.json);;All files (*)"));
    if (!p.isEmpty()) loadFile(p);
  });
  connect(save_, &QPushButton::clicked, this, [this] {
    if (!dialogsEnabled()) return;
    const QString opencv = tr("OpenCV YAML/XML (*.yaml *.yml *.xml)");
    const QString ros = tr("ROS camera_info YAML (*.yaml)");
    QString filter;
    const QString p = QFileDialog::getSaveFileName(this, tr("Save intrinsics"),
                                                   QString::fromStdString(doc_->sessionDir()),
                                                   opencv + ";;" + ros, &filter);
    if (!p.isEmpty()) saveFile(p, filter == ros);
  });
}

void IntrinsicsPanel::buildCalibrationBox() {
  auto* box = new QGroupBox(tr("Calibrate from the images"));
  auto* v = new QVBoxLayout(box);
  auto* row = new QHBoxLayout;
  calibModel_ = new QComboBox;
  calibModel_->setObjectName("intrinsicsCalibModel");
  for (auto m : {camera::DistortionModel::RadialTangential, camera::DistortionModel::Rational,
                 camera::DistortionModel::Fisheye})
    calibModel_->addItem(camera::distortionModelName(m), static_cast<int>(m));
  calibModel_->setToolTip(
      tr("Distortion model to calibrate: plumb-bob for most lenses, rational "
         "for strong wide-angle distortion, fisheye for fisheye lenses"));
  calibrate_ = new QPushButton(tr("Calibrate"));
  calibrate_->setObjectName("intrinsicsCalibrate");
  cancel_ = new QPushButton(tr("Cancel"));
  cancel_->setObjectName("intrinsicsCancel");
  cancel_->setToolTip(tr("Stop the running calibration (the session is not changed)"));
  row->addWidget(new QLabel(tr("Model")));
  row->addWidget(calibModel_, 1);
  v->addLayout(row);
  auto* run = new QHBoxLayout;
  run->addWidget(calibrate_);
  run->addWidget(cancel_);
  run->addStretch(1);
  v->addLayout(run);
  apply_ = new QPushButton(tr("Apply"));
  run->addWidget(apply_);
  progress_ = new QProgressBar;
  progress_->setObjectName("intrinsicsProgress");
  progress_->setRange(0, 100);
  progress_->setToolTip(tr("Detection of the target in every image, then the calibration"));
  v->addWidget(progress_);
  calibSummary_ = valueLabel("intrinsicsCalibSummary",
                             tr("The calibrated intrinsics, their RMS and the outlier images"));
  v->addWidget(calibSummary_);
  views_ = new QTableWidget(0, 3);
  views_->setObjectName("intrinsicsViews");
  views_->setHorizontalHeaderLabels({tr("Sample"), tr("RMS (px)"), tr("Image")});
  views_->setToolTip(
      tr("Reprojection RMS of each image used; outliers (red) reproject far worse "
         "than the others: check their corners or remove them"));
  views_->verticalHeader()->hide();
  views_->verticalHeader()->setDefaultSectionSize(20);
  views_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  views_->setSelectionBehavior(QAbstractItemView::SelectRows);
  views_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  views_->horizontalHeader()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
  views_->horizontalHeader()->setStretchLastSection(true);
  views_->setMinimumHeight(100);
  v->addWidget(views_, 1);
  apply_->setObjectName("intrinsicsApply");
  apply_->setToolTip(
      tr("Make the calibrated intrinsics the session's camera; the target poses "
         "are estimated again (undo with Ctrl+Z)"));
  boxes_->addWidget(box, 1);
  connect(calibrate_, &QPushButton::clicked, this, &IntrinsicsPanel::startCalibration);
  connect(cancel_, &QPushButton::clicked, &job_, &JobRunner::cancel);
  connect(apply_, &QPushButton::clicked, this, &IntrinsicsPanel::applyCalibration);
}

QString IntrinsicsPanel::bannerText() const {
  return banner_->isVisible() ? banner_->text() : QString();
}

void IntrinsicsPanel::showBanner(const QString& text, bool error) {
  banner_->setText(text);
  banner_->setStyleSheet(error ? "QLabel { background: #fde2e1; color: #8a1c12; padding: 6px; "
                                 "border: 1px solid #e0a09a; border-radius: 3px; }"
                               : "QLabel { background: #e6f2e6; color: #1d4d1d; padding: 6px; "
                                 "border: 1px solid #a8cfa8; border-radius: 3px; }");
  banner_->show();
  emit statusMessage(text, error);
}

void IntrinsicsPanel::refresh() {
  const session::Session& s = doc_->session();
  const bool known = session::intrinsicsKnown(s);
  if (!s.camera) {
    source_->setText(
        tr("<b>none</b>: load a file or calibrate from the images (the drawings "
           "assume a nominal 640×480 camera, f = 600 px)"));
  } else {
    source_->setText(known ? sourceText(*s.camera) : "<b>" + sourceText(*s.camera) + "</b>");
  }
  const camera::CameraIntrinsics* k = s.camera ? &s.camera->intrinsics : nullptr;
  const QString dash = QStringLiteral("–");
  size_->setText(k && k->width > 0 ? QString("%1 × %2 px").arg(k->width).arg(k->height) : dash);
  focal_->setText(k ? QString("%1,  %2 px").arg(k->fx, 0, 'f', 2).arg(k->fy, 0, 'f', 2) : dash);
  centre_->setText(k ? QString("%1,  %2 px").arg(k->cx, 0, 'f', 2).arg(k->cy, 0, 'f', 2) : dash);
  skew_->setText(k ? QString::number(k->skew, 'g', 4) : dash);
  model_->setText(k ? QString::fromUtf8(camera::distortionModelName(k->model)) : dash);
  coefficients_->setText(k ? coefficientText(*k) : dash);
  rms_->setText(s.camera && s.camera->calibrationRmsPx > 0
                    ? QString("%1 px").arg(s.camera->calibrationRmsPx, 0, 'f', 3)
                    : dash);
  save_->setEnabled(k != nullptr);
  const bool busy = job_.isBusy();
  const bool hasImages = std::any_of(s.samples.begin(), s.samples.end(),
                                     [](const auto& x) { return !x.image.empty(); });
  calibrate_->setEnabled(!busy && s.target && hasImages);
  calibrate_->setToolTip(
      !s.target    ? tr("The session has no target description: calibration needs the board")
      : !hasImages ? tr("The session has no images to calibrate from")
                   : tr("Detect the target in the session's images and calibrate the intrinsics "
                        "with the chosen model (in the background)"));
  calibModel_->setEnabled(!busy);
  load_->setEnabled(!busy);
  cancel_->setEnabled(busy);
  progress_->setVisible(busy);
  apply_->setEnabled(!busy && candidate_.has_value());
}

QString IntrinsicsPanel::sizeWarning(const camera::CameraIntrinsics& k) const {
  std::vector<targets::TargetDetection> dets;
  for (const auto& x : doc_->samples())
    if (x.detection) dets.push_back(*x.detection);
  const camera::ImageSizeVote size = camera::mostCommonImageSize(dets);
  if (k.width <= 0 || size.distinctSizes == 0 || (k.width == size.width && k.height == size.height))
    return {};
  return tr(" Warning: they are for %1×%2 images, the session's are %3×%4: check that the file "
            "is for this camera and resolution.")
      .arg(k.width)
      .arg(k.height)
      .arg(size.width)
      .arg(size.height);
}

bool IntrinsicsPanel::loadFile(const QString& path) {
  auto k = camera::loadIntrinsics(path.toStdString());
  if (!k) {
    showBanner(
        tr("Cannot load intrinsics from %1: %2. Choose an OpenCV YAML/XML "
           "(camera_matrix, distortion_coefficients), a ROS camera_info YAML or a ViSP "
           "camera XML; the session's intrinsics are unchanged.")
            .arg(QDir::toNativeSeparators(path), QString::fromStdString(k.status().message())),
        true);
    return false;
  }
  const std::string file = QFileInfo(path).absoluteFilePath().toStdString();
  const std::string shown = doc_->filePath().isEmpty()
                                ? file
                                : session::relativeToSession(file, doc_->filePath().toStdString());
  const QString name = QFileInfo(path).fileName();
  if (Status st = pushIntrinsics(*doc_, session::CameraInfo{*k, "file:" + shown, 0.0},
                                 tr("Load intrinsics %1").arg(name));
      !st) {
    showBanner(tr("Cannot use the intrinsics of %1: %2; the session's intrinsics are unchanged.")
                   .arg(QDir::toNativeSeparators(path), QString::fromStdString(st.message())),
               true);
    return false;
  }
  showBanner(tr("Loaded %1: %2, fx %3 px (Ctrl+Z undoes it).")
                     .arg(name, camera::distortionModelName(k->model))
                     .arg(k->fx, 0, 'f', 2) +
                 sizeWarning(*k),
             false);
  return true;
}

bool IntrinsicsPanel::saveFile(const QString& path, bool ros) {
  const auto& camera = doc_->session().camera;
  if (!camera) {
    showBanner(tr("The session has no intrinsics to save: load or calibrate them first."), true);
    return false;
  }
  const Status st = ros ? camera::saveRosCameraInfo(path.toStdString(), camera->intrinsics)
                        : camera::saveIntrinsicsOpenCv(path.toStdString(), camera->intrinsics);
  if (!st) {
    showBanner(tr("Cannot write %1: %2")
                   .arg(QDir::toNativeSeparators(path), QString::fromStdString(st.message())),
               true);
    return false;
  }
  showBanner(tr("Wrote %1 (%2).")
                 .arg(QDir::toNativeSeparators(path),
                      ros ? tr("ROS camera_info") : tr("OpenCV FileStorage")),
             false);
  return true;
}

bool IntrinsicsPanel::startCalibration() {
  const session::Session& s = doc_->session();
  if (job_.isBusy() || !s.target) return false;
  jobs::SessionImages images = jobs::sessionImages(s, doc_->filePath().toStdString(), false);
  if (images.paths.empty()) {
    showBanner(
        tr("No images to calibrate from%1.")
            .arg(images.refused.empty() ? QString()
                                        : ": " + QString::fromStdString(images.refused.front())),
        true);
    return false;
  }
  jobs::ImageIntrinsicsOptions o;
  o.calibration.model = static_cast<camera::DistortionModel>(calibModel_->currentData().toInt());
  discardCandidate();
  candidateIds_ = images.sampleIds;
  const targets::TargetSpec target = *s.target;
  startedGeneration_ = generation_;
  const bool started = job_.start(
      tr("Calibrating intrinsics"),
      [paths = std::move(images.paths), target, o](ProgressSink& progress, const StopToken& stop) {
        auto r = jobs::calibrateIntrinsicsFromImages(paths, target, o, progress, stop);
        if (!r) return JobOutput{r.status(), {}};
        return JobOutput{Status::ok(), std::make_shared<jobs::ImageIntrinsicsOutcome>(*r)};
      });
  if (started) {
    banner_->hide();
    calibSummary_->setText(tr("Detecting the target in %1 images…").arg(candidateIds_.size()));
  }
  refresh();
  return started;
}

void IntrinsicsPanel::onCalibrationFinished(const JobOutput& out) {
  if (startedGeneration_ != generation_) {  // started on the session before this one
    refresh();
    emit calibrationFinished(false);
    return;
  }
  if (!out.status) {
    const bool cancelled = out.status.code() == StatusCode::Cancelled;
    calibSummary_->setText(cancelled ? tr("Calibration cancelled.") : QString());
    if (!cancelled)
      showBanner(tr("Calibration failed: %1").arg(QString::fromStdString(out.status.message())),
                 true);
    refresh();
    emit calibrationFinished(false);
    return;
  }
  const auto outcome = std::any_cast<std::shared_ptr<jobs::ImageIntrinsicsOutcome>>(out.value);
  candidate_ = *outcome;
  fillViews(*candidate_);
  refresh();
  emit calibrationFinished(true);
}

void IntrinsicsPanel::fillViews(const jobs::ImageIntrinsicsOutcome& outcome) {
  const camera::IntrinsicCalibrationResult& r = outcome.result;
  views_->setRowCount(static_cast<int>(r.views.size()));
  QStringList outliers;
  for (size_t k = 0; k < r.views.size(); ++k) {
    const size_t i = r.views[k];
    const QString id = i < candidateIds_.size() ? QString::fromStdString(candidateIds_[i]) : "";
    const QString rms = QString::number(r.viewRmsPx[k], 'f', 3);
    auto* idItem = new QTableWidgetItem(id);
    auto* rmsItem = new QTableWidgetItem(rms);
    rmsItem->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    auto* imageItem =
        new QTableWidgetItem(QFileInfo(QString::fromStdString(outcome.paths[i])).fileName());
    imageItem->setToolTip(QString::fromStdString(outcome.paths[i]));
    const int row = static_cast<int>(k);
    views_->setItem(row, 0, idItem);
    views_->setItem(row, 1, rmsItem);
    views_->setItem(row, 2, imageItem);
    if (r.viewOutlier[k]) {
      outliers << QString("%1 (%2 px)").arg(id, rms);
      for (int c = 0; c < 3; ++c) {
        views_->item(row, c)->setBackground(QColor(0xfd, 0xd5, 0xd2));
        QFont f = views_->item(row, c)->font();
        f.setBold(true);
        views_->item(row, c)->setFont(f);
      }
    }
  }
  const camera::CameraIntrinsics& c = r.intrinsics;
  QString text = tr("<b>%1</b>, %2 of %3 images, RMS <b>%4 px</b><br>fx %5, fy %6, cx %7, "
                    "cy %8 px")
                     .arg(camera::distortionModelName(c.model))
                     .arg(r.views.size())
                     .arg(outcome.paths.size())
                     .arg(r.rmsPx, 0, 'f', 3)
                     .arg(c.fx, 0, 'f', 1)
                     .arg(c.fy, 0, 'f', 1)
                     .arg(c.cx, 0, 'f', 1)
                     .arg(c.cy, 0, 'f', 1);
  text += outliers.isEmpty()
              ? tr("<br>No outlier image.")
              : tr("<br><span style='color:#b00000'>Outlier images: %1: check their corners or "
                   "exclude them and calibrate again.</span>")
                    .arg(outliers.join(", "));
  if (!outcome.warnings.empty())
    text += tr("<br>%1 image(s) without the target.").arg(outcome.warnings.size());
  calibSummary_->setText(text);
}

bool IntrinsicsPanel::applyCalibration() {
  if (!candidate_ || job_.isBusy()) return false;
  const camera::IntrinsicCalibrationResult& r = candidate_->result;
  const QString model = camera::distortionModelName(r.intrinsics.model);
  if (Status st = pushIntrinsics(*doc_, session::CameraInfo{r.intrinsics, "calibrated", r.rmsPx},
                                 tr("Apply calibrated intrinsics (%1)").arg(model));
      !st) {
    showBanner(tr("Cannot apply the calibration: %1").arg(QString::fromStdString(st.message())),
               true);
    return false;
  }
  showBanner(tr("Applied the %1 calibration (RMS %2 px); the target poses were estimated again. "
                "Solve (F5) again.")
                 .arg(model)
                 .arg(r.rmsPx, 0, 'f', 3),
             false);
  refresh();
  return true;
}

void IntrinsicsPanel::discardCandidate() {
  candidate_.reset();
  candidateIds_.clear();
  views_->setRowCount(0);
  const auto& samples = doc_->samples();
  const bool hasImages =
      std::any_of(samples.begin(), samples.end(), [](const auto& x) { return !x.image.empty(); });
  calibSummary_->setText(hasImages ? tr("Not calibrated in this window yet.")
                                   : tr("This session has no images: load the intrinsics from "
                                        "a file instead."));
  refresh();
}

}  // namespace hew::gui
