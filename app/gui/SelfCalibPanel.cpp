#include "gui/SelfCalibPanel.h"

#include "gui/FormWidgets.h"
#include "gui/SelfCalibViews.h"
#include "widgets/ChartView.h"
#include "widgets/ImageView.h"
#include "widgets/SceneView.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QShortcut>
#include <QSpinBox>
#include <QSplitter>
#include <QStackedWidget>
#include <QTabWidget>
#include <QTextBrowser>
#include <QVBoxLayout>

namespace hew::gui {

SelfCalibPanel::SelfCalibPanel(QWidget* parent) : QWidget(parent) {
  setObjectName("selfCalibPanel");
  auto* settings = new QWidget;
  auto* sl = new QVBoxLayout(settings);
  sl->setContentsMargins(0, 0, 0, 0);
  auto* intro =
      new QLabel(tr("Hand-eye calibration <b>without a target</b> (thesis chapter 3): "
                    "the camera's intrinsics and X = camera_from_gripper from image "
                    "tracks of an unknown scene and the robot's own motions."));
  intro->setWordWrap(true);
  sl->addWidget(intro);
  sl->addWidget(buildInputBox());
  sl->addWidget(buildBundleBox());
  auto* buttons = new QHBoxLayout;
  run_ = new QPushButton(tr("&Run self-calibration"));
  run_->setObjectName("selfCalibRun");
  run_->setToolTip(
      tr("Recover the intrinsics and X from the images alone, in a worker "
         "(Ctrl+Return)"));
  cancel_ = new QPushButton(tr("Cancel"));
  cancel_->setObjectName("selfCalibCancel");
  cancel_->setToolTip(tr("Stop the running self-calibration (Esc)"));
  cancel_->setEnabled(false);
  buttons->addWidget(run_);
  buttons->addWidget(cancel_);
  sl->addLayout(buttons);
  progress_ = new QProgressBar;
  progress_->setRange(0, 100);
  progress_->setValue(0);
  sl->addWidget(progress_);
  status_ = new QLabel(tr("Not run yet."));
  status_->setObjectName("selfCalibStatus");
  status_->setWordWrap(true);
  sl->addWidget(status_);
  sl->addStretch(1);
  settings->setMinimumWidth(330);
  settings->setMaximumWidth(400);

  text_ = new QTextBrowser;
  text_->setObjectName("selfCalibResult");
  // Break lines between words only (QTextEdit's default also breaks inside "0.64").
  text_->setWordWrapMode(QTextOption::WordWrap);
  text_->setHtml(tr("<p>Choose an input and press <b>Run self-calibration</b> (Ctrl+Return).</p>"));
  auto* views = new QTabWidget;
  views->setObjectName("selfCalibViews");
  scene_ = new widgets::SceneView;
  scene_->setObjectName("selfCalibScene");
  residuals_ = new widgets::ChartView;
  residuals_->setObjectName("selfCalibResiduals");
  views->setUsesScrollButtons(true);  // the tab bar must not widen the page
  views->addTab(scene_, tr("3D: frames and points"));
  views->setTabToolTip(0, tr("Gripper frames, camera frusta through the recovered X and the "
                             "reconstructed points"));
  views->addTab(residuals_, tr("Residuals per image"));
  views->addTab(buildTrackView(), tr("Tracks on the images"));
  auto* split = new QSplitter(Qt::Horizontal);
  split->addWidget(text_);
  split->addWidget(views);
  split->setStretchFactor(0, 2);
  split->setStretchFactor(1, 3);
  split->setSizes({440, 560});  // the result's tables need about 440 px

  auto* layout = new QHBoxLayout(this);
  layout->addWidget(settings);
  layout->addWidget(split, 1);

  connect(run_, &QPushButton::clicked, this, &SelfCalibPanel::run);
  connect(cancel_, &QPushButton::clicked, this, &SelfCalibPanel::cancel);
  auto* runKey = new QShortcut(QKeySequence(tr("Ctrl+Return")), this);
  runKey->setContext(Qt::WidgetWithChildrenShortcut);
  connect(runKey, &QShortcut::activated, this, &SelfCalibPanel::run);
  connect(&job_, &JobRunner::progress, this, [this](int v, const QString& m) {
    progress_->setValue(v);
    status_->setText(m);
  });
  connect(&job_, &JobRunner::finished, this, &SelfCalibPanel::onFinished);
}

SelfCalibPanel::~SelfCalibPanel() = default;

QWidget* SelfCalibPanel::buildInputBox() {
  auto* box = new QGroupBox(tr("Input"));
  auto* l = new QVBoxLayout(box);
  source_ = new QComboBox;
  source_->setObjectName("selfCalibSource");
  source_->addItems(
      {tr("Synthetic scene (thesis Tab. 3.1, with truth)"), tr("Eye-in-hand session file")});
  source_->setToolTip(
      tr("A synthetic scene with known truth (thesis §3.6), or the images of "
         "an eye-in-hand session"));
  l->addWidget(source_);
  sourcePages_ = new QStackedWidget;
  auto* synthetic = new QWidget;
  auto* sf = new QFormLayout(synthetic);
  sf->setContentsMargins(0, 0, 0, 0);
  positions_ = new QSpinBox;
  positions_->setObjectName("selfCalibPositions");
  positions_->setRange(3, 7);
  positions_->setValue(7);
  positions_->setToolTip(tr("How many robot positions observe the scene (the thesis uses 7)"));
  sf->addRow(tr("Robot positions"), positions_);
  noise_ = doubleSpin(0, 5, 0.2, 2, 0.1, tr(" px"), "selfCalibNoise");
  noise_->setToolTip(tr("Gaussian noise added to the synthetic image points"));
  sf->addRow(tr("Image noise σ"), noise_);
  motions_ = new QComboBox;
  motions_->setObjectName("selfCalibMotions");
  motions_->addItems({tr("general (both conditions hold)"), tr("parallel axes (SCARA: refused)"),
                      tr("spherical, zero pitch (refused)")});
  motions_->setToolTip(
      tr("The robot motions: general, or one of the two degenerate sets the "
         "method must refuse (§3.5)"));
  sf->addRow(tr("Motions"), motions_);
  seed_ = new QSpinBox;
  seed_->setObjectName("selfCalibSeed");
  seed_->setRange(0, 1000000);
  seed_->setValue(1995);
  seed_->setToolTip(tr("The same seed draws the same scene and noise"));
  sf->addRow(tr("Random seed"), seed_);
  sourcePages_->addWidget(synthetic);

  auto* session = new QWidget;
  auto* ff = new QFormLayout(session);
  ff->setContentsMargins(0, 0, 0, 0);
  auto* pathRow = new QHBoxLayout;
  sessionPath_ = new QLineEdit;
  sessionPath_->setObjectName("selfCalibSessionPath");
  sessionPath_->setPlaceholderText(tr("session.json"));
  sessionPath_->setToolTip(tr("The eye-in-hand session whose images give the tracks"));
  auto* browse = new QPushButton(tr("&Browse…"));
  browse->setToolTip(tr("Choose the session file"));
  pathRow->addWidget(sessionPath_, 1);
  pathRow->addWidget(browse);
  ff->addRow(tr("Session"), pathRow);
  features_ = new QComboBox;
  features_->setObjectName("selfCalibFeatures");
  features_->addItems({"target-corners", "sift", "orb", "akaze"});
  features_->setToolTip(
      tr("target-corners: the target's corners as anonymous points (only "
         "their ids join observations); sift/orb/akaze: image features"));
  ff->addRow(tr("Tracks from"), features_);
  sourcePages_->addWidget(session);
  l->addWidget(sourcePages_);
  connect(source_, &QComboBox::currentIndexChanged, sourcePages_, &QStackedWidget::setCurrentIndex);
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString p = QFileDialog::getOpenFileName(this, tr("Eye-in-hand session"), QString(),
                                                   tr("Sessions (*.json)"));
    if (!p.isEmpty()) sessionPath_->setText(p);
  });
  return box;
}

QWidget* SelfCalibPanel::buildBundleBox() {
  auto* box = new QGroupBox(tr("Euclidean bundle adjustment"));
  auto* f = new QFormLayout(box);
  bundle_ = new QCheckBox(tr("refine intrinsics, X and points"));
  bundle_->setObjectName("selfCalibBundle");
  bundle_->setChecked(true);
  bundle_->setToolTip(
      tr("After the closed form, refine everything by minimising the "
         "reprojection error with the robot poses as noisy measurements"));
  f->addRow(bundle_);
  const selfcalib::SelfCalibSettings d;
  pixelSigma_ = doubleSpin(0.01, 10, d.pixelSigmaPx, 2, 0.1, tr(" px"), "selfCalibPixelSigma");
  robotSigmaDeg_ = doubleSpin(0, 10, d.robotSigmaDeg, 2, 0.1, tr(" °"), "selfCalibRobotSigmaDeg");
  robotSigmaMm_ = doubleSpin(0, 100, d.robotSigmaMm, 1, 0.5, tr(" mm"), "selfCalibRobotSigmaMm");
  pixelSigma_->setToolTip(tr("The image noise the bundle's weights assume"));
  robotSigmaDeg_->setToolTip(tr("The robot's rotation noise the bundle's weights assume"));
  robotSigmaMm_->setToolTip(tr("The robot's translation noise the bundle's weights assume"));
  f->addRow(tr("Image noise σ"), pixelSigma_);
  f->addRow(tr("Robot rotation σ"), robotSigmaDeg_);
  f->addRow(tr("Robot translation σ"), robotSigmaMm_);
  connect(bundle_, &QCheckBox::toggled, this, [this](bool on) {
    for (QWidget* w : {static_cast<QWidget*>(pixelSigma_), static_cast<QWidget*>(robotSigmaDeg_),
                       static_cast<QWidget*>(robotSigmaMm_)})
      w->setEnabled(on);
  });
  return box;
}

selfcalib::SceneOptions SelfCalibPanel::sceneOptions() const {
  selfcalib::SceneOptions o;
  o.positions = positions_->value();
  o.noisePx = noise_->value();
  o.seed = static_cast<unsigned>(seed_->value());
  const selfcalib::SceneMotions kinds[] = {selfcalib::SceneMotions::General,
                                           selfcalib::SceneMotions::ParallelAxes,
                                           selfcalib::SceneMotions::Spherical};
  o.motions = kinds[std::max(0, motions_->currentIndex())];
  return o;
}

selfcalib::SelfCalibSettings SelfCalibPanel::settings() const {
  selfcalib::SelfCalibSettings s;
  s.euclideanBundle = bundle_->isChecked();
  s.pixelSigmaPx = pixelSigma_->value();
  s.robotSigmaDeg = robotSigmaDeg_->value();
  s.robotSigmaMm = robotSigmaMm_->value();
  return s;
}

void SelfCalibPanel::setSessionPath(const QString& path) {
  source_->setCurrentIndex(1);
  sessionPath_->setText(path);
}

QString SelfCalibPanel::resultText() const { return text_->toPlainText(); }

void SelfCalibPanel::run() {
  if (job_.isBusy()) return;
  const bool synthetic = source_->currentIndex() == 0;
  const std::string path = sessionPath_->text().toStdString();
  if (!synthetic && path.empty()) {
    status_->setText(tr("Choose an eye-in-hand session file first."));
    return;
  }
  const selfcalib::SceneOptions scene = sceneOptions();
  const std::string features = features_->currentText().toStdString();
  const selfcalib::SelfCalibSettings s = settings();
  // Everything the worker needs is copied in: it never touches the page.
  job_.start("selfcalibrate", [=](ProgressSink& progress, const StopToken& stop) -> JobOutput {
    auto out = std::make_shared<SelfCalibOutcome>();
    if (synthetic) {
      progress.report(0.0, "synthetic Tab. 3.1 scene");
      out->input = selfcalib::syntheticInput(scene);
    } else {
      progress.report(0.0, "tracks from " + features);
      auto in = selfcalib::loadSessionInput(path, features, progress, stop);
      if (!in) return {in.status(), {}};
      out->input = std::move(*in);
    }
    const selfcalib::SelfCalibOptions o = selfcalib::selfCalibOptionsFor(out->input, s);
    auto r = selfcalib::runSelfCalibration(o, out->input.tracks, out->input.baseFromGripper,
                                           progress, stop);
    if (!r) return {r.status(), {}};
    out->result = std::move(*r);
    out->residuals = selfcalib::imageResiduals(out->input, out->result);
    return {Status::ok(), std::shared_ptr<const SelfCalibOutcome>(std::move(out))};
  });
  setRunning(true);
  progress_->setValue(0);
  status_->setText(tr("Running…"));
}

void SelfCalibPanel::cancel() {
  if (!job_.isBusy()) return;
  job_.cancel();
  status_->setText(tr("Cancelling…"));
}

void SelfCalibPanel::setRunning(bool running) {
  run_->setEnabled(!running);
  cancel_->setEnabled(running);
}

void SelfCalibPanel::onFinished(const JobOutput& out) {
  setRunning(false);
  if (!out.status) {
    const bool cancelled = out.status.code() == StatusCode::Cancelled;
    const QString why = QString::fromStdString(out.status.message());
    status_->setText(cancelled ? tr("Cancelled: nothing changed.") : why);
    status_->setStyleSheet(cancelled ? QString() : "color: #b00000");
    if (!cancelled) {
      outcome_.reset();
      text_->setHtml(QString("<p style='color:#b00000'><b>Self-calibration refused or failed</b>"
                             "</p><p>%1</p>")
                         .arg(why.toHtmlEscaped()));
    }
    emit statusMessage(status_->text(), !cancelled);
    emit runFinished(false);
    return;
  }
  outcome_ = std::any_cast<std::shared_ptr<const SelfCalibOutcome>>(out.value);
  showOutcome(*outcome_);
  status_->setStyleSheet(QString());
  status_->setText(tr("Done: %1 images, %2 tracks, reprojection RMS %3 px.")
                       .arg(outcome_->input.tracks.imageCount)
                       .arg(outcome_->input.tracks.tracks.size())
                       .arg(outcome_->result.rmsPx, 0, 'f', 3));
  progress_->setValue(100);
  emit statusMessage(status_->text(), false);
  emit runFinished(true);
}

void SelfCalibPanel::showOutcome(const SelfCalibOutcome& o) {
  text_->setHtml(selfCalibHtml(o));
  scene_->setSnapshot(selfCalibSnapshot(o));
  scene_->resetCamera();
  residuals_->setChart(selfCalibResidualChart(o));
  imageIndex_->setRange(1, std::max(1, static_cast<int>(o.residuals.size())));
  imageIndex_->setValue(1);
  showImage(0);
}

QWidget* SelfCalibPanel::buildTrackView() {
  auto* w = new QWidget;
  auto* l = new QVBoxLayout(w);
  l->setContentsMargins(2, 2, 2, 2);
  auto* row = new QHBoxLayout;
  row->addWidget(new QLabel(tr("Image")));
  imageIndex_ = new QSpinBox;
  imageIndex_->setObjectName("selfCalibImageIndex");
  imageIndex_->setRange(1, 1);
  imageIndex_->setToolTip(tr("Which image's tracks and residuals to show"));
  row->addWidget(imageIndex_);
  imageNote_ = new QLabel(tr("Run to see each image's tracks."));
  imageNote_->setWordWrap(true);
  row->addWidget(imageNote_, 1);
  l->addLayout(row);
  image_ = new widgets::ImageView;
  image_->setObjectName("selfCalibImage");
  l->addWidget(image_, 1);
  connect(imageIndex_, &QSpinBox::valueChanged, this, [this](int v) { showImage(v - 1); });
  return w;
}

void SelfCalibPanel::showImage(int index) {
  if (!outcome_ || index < 0 || index >= static_cast<int>(outcome_->residuals.size())) {
    image_->setSample(nullptr, widgets::CameraIntrinsics(), 1.0);
    return;
  }
  const auto& in = outcome_->input;
  const auto i = static_cast<size_t>(index);
  widgets::SampleView v;
  v.id = i < in.ids.size() ? in.ids[i] : std::to_string(i + 1);
  v.imagePath = i < in.imagePaths.size() ? in.imagePaths[i] : std::string();
  v.detectedCorners = outcome_->residuals[i].observedPx;
  v.reprojectedCorners = outcome_->residuals[i].predictedPx;
  widgets::CameraIntrinsics camera;
  camera.width = in.width;
  camera.height = in.height;
  image_->setSample(&v, camera, 1.0);
  imageNote_->setText(
      tr("%1 tracks seen: green circles the observed pixels, red crosses their "
         "reprojection, yellow the residual ×%2. RMS %3 px.")
          .arg(v.detectedCorners.size())
          .arg(image_->magnification(), 0, 'f', 0)
          .arg(i < outcome_->result.perImageRmsPx.size() ? outcome_->result.perImageRmsPx[i] : 0.0,
               0, 'f', 3));
}

}  // namespace hew::gui
