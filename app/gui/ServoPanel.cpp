#include "gui/ServoPanel.h"

#include "gui/FormWidgets.h"
#include "gui/ServoImageView.h"
#include "widgets/ChartView.h"
#include "widgets/SceneView.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QShortcut>
#include <QSpinBox>
#include <QSplitter>
#include <QTabWidget>
#include <QVBoxLayout>

#include <chrono>
#include <condition_variable>
#include <mutex>

namespace hew::gui {

// The worker's side of the trace: appended under the mutex, read by the GUI's timer.
// What the worker and the page share. Pause and step: after each recorded step the worker
// waits while `paused` and no step is granted (`stepsGranted`), waking at every change and
// every 50 ms to see a stop request, so the GUI thread never waits for it.
struct ServoPanel::Shared {
  std::mutex mutex;
  std::condition_variable changed;
  std::vector<Eigen::Vector2d> goalPx;
  std::vector<servo::ServoSimStep> steps;
  bool paused = false;
  int stepsGranted = 0;

  void waitWhilePaused(const StopToken& stop) {
    std::unique_lock<std::mutex> lock(mutex);
    while (paused && stepsGranted == 0 && !stop.stopRequested())
      changed.wait_for(lock, std::chrono::milliseconds(50));
    if (stepsGranted > 0) --stepsGranted;
  }
};

namespace {

const widgets::Rgb kColours[] = {{0.12, 0.47, 0.71}, {0.17, 0.63, 0.17}, {0.58, 0.40, 0.74},
                                 {1.00, 0.50, 0.05}, {0.09, 0.75, 0.81}, {0.55, 0.34, 0.29}};

widgets::ChartSpec errorChart(const ServoTrace& t, double tolerancePx) {
  widgets::ChartSpec c;
  c.title = "||s* - s|| per iteration (log scale)";
  c.xTitle = "iteration k (one command every t_e)";
  c.yTitle = "||s* - s|| (px)";
  c.logY = true;
  widgets::ChartSeries e;
  e.name = "||s* - s||";
  for (const auto& s : t.steps) {
    e.x.push_back(s.state.iteration);
    e.y.push_back(s.state.errorNormPx);
  }
  widgets::ChartSeries tol;
  tol.name = "stop below";
  tol.colour = {0.86, 0.12, 0.14};
  tol.width = 1.5f;
  tol.x = {0.0, std::max(1.0, e.x.empty() ? 1.0 : e.x.back())};
  tol.y = {tolerancePx, tolerancePx};
  c.series = {e, tol};
  return c;
}

widgets::ChartSpec componentChart(const ServoTrace& t) {
  widgets::ChartSpec c;
  c.title = "Components of s* - s per iteration";
  c.xTitle = "iteration k";
  c.yTitle = "error (px)";
  const size_t n = t.steps.empty() ? 0 : static_cast<size_t>(t.steps.front().state.errorPx.size());
  for (size_t i = 0; i < n; ++i) {
    widgets::ChartSeries s;
    s.name = (i % 2 == 0 ? "u" : "v") + std::to_string(i / 2 + 1);
    s.colour = kColours[(i / 2) % 6];
    s.width = i % 2 == 0 ? 2.0f : 1.0f;
    for (const auto& st : t.steps) {
      s.x.push_back(st.state.iteration);
      s.y.push_back(st.state.errorPx(static_cast<Eigen::Index>(i)));
    }
    c.series.push_back(std::move(s));
  }
  return c;
}

// The cell in the fixed camera's frame (drawn as the "base"): the camera's frustum at the
// origin, the gripper frame at about 25 images of the run (its true pose), the gripper points
// at the last image. Eye-to-hand, as in chapter 5.
widgets::SceneSnapshot gripperScene(const ServoTrace& t) {
  widgets::SceneSnapshot s;
  s.eyeInHand = false;
  s.title = "servo: gripper path in the camera frame";
  const size_t n = t.steps.size();
  const size_t stride = std::max<size_t>(1, n / 25);
  std::vector<size_t> shown;
  for (size_t k = 0; k < n; k += stride) shown.push_back(k);
  if (n > 0 && shown.back() != n - 1) shown.push_back(n - 1);  // the last image too
  for (size_t k : shown) {
    widgets::SampleView v;
    v.id = "k" + std::to_string(t.steps[k].state.iteration);
    v.baseFromGripper = t.steps[k].trueCameraFromGripper;
    v.hasCameraPose = false;
    s.samples.push_back(v);
  }
  const pose::PinholeIntrinsics k = servo::ServoSetup::thesisIntrinsics();
  s.camera.width = s.camera.height = 512;
  s.camera.fx = k.fx, s.camera.fy = k.fy, s.camera.cx = k.cx, s.camera.cy = k.cy;
  s.cameraKnown = true;
  s.baseFromCamera = geometry::Rigid3::identity();
  if (n > 0)
    for (const auto& p : servo::ServoSetup::thesisPoints())
      s.pointsInBase.push_back(t.steps.back().trueCameraFromGripper * p);
  s.legend = {"frame 'base' here = the fixed camera (camera frame, m)",
              "spheres + axes: the gripper's true pose along the run",
              "orange dots: the gripper points b_j at the last image"};
  return s;
}

}  // namespace

ServoPanel::ServoPanel(QWidget* parent) : QWidget(parent), shared_(std::make_shared<Shared>()) {
  setObjectName("servoPanel");
  image_ = new ServoImageView;
  errorNorm_ = new widgets::ChartView;
  errorNorm_->setObjectName("servoErrorNorm");
  components_ = new widgets::ChartView;
  components_->setObjectName("servoErrorComponents");
  auto* charts = new QTabWidget;
  charts->setObjectName("servoCharts");
  charts->addTab(errorNorm_, tr("‖s* − s‖"));
  charts->addTab(components_, tr("Error components"));
  scene_ = new widgets::SceneView;
  scene_->setObjectName("servoScene");
  charts->addTab(scene_, tr("3D: gripper path"));
  auto* split = new QSplitter(Qt::Horizontal);
  split->addWidget(image_);
  split->addWidget(charts);
  split->setStretchFactor(0, 1);
  split->setStretchFactor(1, 1);
  split->setSizes({1000, 1000});  // half each: the charts' titles need the width
  auto* layout = new QHBoxLayout(this);
  layout->addWidget(buildSettings());
  layout->addWidget(split, 1);

  poll_.setInterval(100);
  connect(&poll_, &QTimer::timeout, this, &ServoPanel::pullTrace);
  connect(&job_, &JobRunner::finished, this, &ServoPanel::onFinished);
  connect(start_, &QPushButton::clicked, this, &ServoPanel::start);
  connect(stop_, &QPushButton::clicked, this, &ServoPanel::stop);
  auto* runKey = new QShortcut(QKeySequence(tr("Ctrl+Return")), this);
  runKey->setContext(Qt::WidgetWithChildrenShortcut);
  connect(runKey, &QShortcut::activated, this, &ServoPanel::start);
  auto* stopKey = new QShortcut(QKeySequence(tr("Ctrl+.")), this);
  stopKey->setContext(Qt::WidgetWithChildrenShortcut);
  connect(stopKey, &QShortcut::activated, this, &ServoPanel::stop);
  redraw();
}

ServoPanel::~ServoPanel() = default;

QWidget* ServoPanel::buildSettings() {
  auto* w = new QWidget;
  auto* l = new QVBoxLayout(w);
  l->setContentsMargins(0, 0, 0, 0);
  auto* intro =
      new QLabel(tr("Image-based <b>visual servoing</b> with a fixed camera (thesis "
                    "chapter 5, §5.7 simulated cell): T = g Ĵ⁺ (s* − s), eq. 5.34."));
  intro->setWordWrap(true);
  l->addWidget(intro);
  auto* task = new QGroupBox(tr("Task"));
  auto* tf = new QFormLayout(task);
  experiment_ = new QComboBox;
  experiment_->setObjectName("servoExperiment");
  for (const auto& e : servo::thesisExperiments())
    experiment_->addItem(QString("%1: %2").arg(e.id).arg(QString::fromStdString(e.name)));
  experiment_->setToolTip(tr("The goal pose of one of the thesis' experiments (§5.7)"));
  tf->addRow(tr("Goal (§5.7 experiment)"), experiment_);
  errorCase_ = new QComboBox;
  errorCase_->setObjectName("servoErrorCase");
  for (servo::ErrorCase c : servo::allErrorCases())
    errorCase_->addItem(
        QString("%1: %2").arg(servo::errorCaseLetter(c)).arg(servo::errorCaseDescription(c)));
  errorCase_->setToolTip(
      tr("Which calibration errors the controller works with (§5.8: "
         "intrinsics, X, depths), to see how the loop copes"));
  tf->addRow(tr("Model errors (case)"), errorCase_);
  l->addWidget(task);

  l->addWidget(buildControllerBox());

  auto* sensing = new QGroupBox(tr("Camera"));
  auto* sf = new QFormLayout(sensing);
  sensor_ = new QComboBox;
  sensor_->setObjectName("servoSensor");
  sensor_->addItems({tr("exact projections"), tr("rendered blobs + tracker (§5.9)")});
  sensor_->setToolTip(
      tr("Exact projections, or blobs rendered into images and tracked as a "
         "camera would see them (§5.9)"));
  sf->addRow(tr("Image points"), sensor_);
  window_ = new QComboBox;
  window_->setObjectName("servoWindow");
  window_->addItems({tr("fixed"), tr("depth-adapted")});
  window_->setToolTip(
      tr("The tracker's search windows: a fixed size, or scaled with the "
         "estimated depth"));
  sf->addRow(tr("Tracking windows"), window_);
  noise_ = doubleSpin(0, 50, 1.0, 1, 0.5, tr(" grey"), "servoNoise");
  noise_->setToolTip(tr("Grey-level noise added to the rendered images"));
  sf->addRow(tr("Image noise σ"), noise_);
  l->addWidget(sensing);
  auto enableImages = [this](int i) {
    window_->setEnabled(i == 1);
    noise_->setEnabled(i == 1);
  };
  connect(sensor_, &QComboBox::currentIndexChanged, this, enableImages);
  enableImages(0);

  auto* buttons = new QHBoxLayout;
  start_ = new QPushButton(tr("&Start"));
  start_->setObjectName("servoStart");
  start_->setToolTip(tr("Run the servo loop in a worker (Ctrl+Return)"));
  stop_ = new QPushButton(tr("S&top"));
  stop_->setObjectName("servoStop");
  stop_->setToolTip(tr("Stop the loop (Ctrl+.)"));
  stop_->setEnabled(false);
  pause_ = new QPushButton(tr("&Pause"));
  pause_->setObjectName("servoPause");
  pause_->setToolTip(tr("Hold the loop where it is (the worker waits); Resume goes on"));
  pause_->setEnabled(false);
  step_ = new QPushButton(tr("St&ep"));
  step_->setObjectName("servoStep");
  step_->setToolTip(tr("While paused: one more command (one iteration of the loop)"));
  step_->setEnabled(false);
  buttons->addWidget(start_);
  buttons->addWidget(pause_);
  buttons->addWidget(step_);
  buttons->addWidget(stop_);
  connect(pause_, &QPushButton::clicked, this, [this] { setPaused(!isPaused()); });
  connect(step_, &QPushButton::clicked, this, &ServoPanel::stepOnce);
  l->addLayout(buttons);
  summary_ = new QLabel;
  summary_->setObjectName("servoSummary");
  summary_->setWordWrap(true);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  l->addWidget(summary_);
  l->addStretch(1);
  w->setMinimumWidth(330);
  w->setMaximumWidth(400);
  return w;
}

QWidget* ServoPanel::buildControllerBox() {
  auto* control = new QGroupBox(tr("Controller"));
  auto* cf = new QFormLayout(control);
  const servo::ServoOptions d;
  jacobian_ = new QComboBox;
  jacobian_->setObjectName("servoJacobian");
  jacobian_->addItems({tr("variable (pose every step)"), tr("constant (at the goal)")});
  jacobian_->setToolTip(
      tr("The interaction matrix: recomputed from the current pose at every "
         "step, or the one at the goal (eq. 5.34)"));
  cf->addRow(tr("Jacobian Ĵ"), jacobian_);
  gain_ = doubleSpin(0.01, 5, d.gain, 2, 0.05, QString(), "servoGain");
  gain_->setToolTip(tr("The loop gain of the exponential decrease of the error"));
  cf->addRow(tr("Gain g"), gain_);
  period_ = doubleSpin(0.001, 1, d.periodS, 3, 0.01, tr(" s"), "servoPeriod");
  period_->setToolTip(tr("The sampling period of the loop"));
  cf->addRow(tr("Period t_e"), period_);
  tolerance_ = doubleSpin(0.01, 50, d.tolerancePx, 2, 0.1, tr(" px"), "servoTolerance");
  tolerance_->setToolTip(tr("The loop stops when the image error falls below this"));
  cf->addRow(tr("Stop at ‖s* − s‖ <"), tolerance_);
  maxIterations_ = new QSpinBox;
  maxIterations_->setObjectName("servoMaxIterations");
  maxIterations_->setRange(1, 100000);
  maxIterations_->setValue(d.maxIterations);
  maxIterations_->setToolTip(
      tr("The loop stops after this many commands if it has not "
         "converged"));
  cf->addRow(tr("Max iterations"), maxIterations_);
  return control;
}

servo::ServoSimOptions ServoPanel::simOptions() const {
  servo::ServoSimOptions o;
  const auto experiments = servo::thesisExperiments();
  o.goalCameraFromGripper =
      experiments[static_cast<size_t>(std::max(0, experiment_->currentIndex()))]
          .goalCameraFromGripper;
  o.errorCase =
      servo::allErrorCases()[static_cast<size_t>(std::max(0, errorCase_->currentIndex()))];
  o.servo.jacobian = jacobian_->currentIndex() == 1 ? servo::JacobianMode::Constant
                                                    : servo::JacobianMode::Variable;
  o.servo.gain = gain_->value();
  o.servo.periodS = period_->value();
  o.servo.tolerancePx = tolerance_->value();
  o.servo.maxIterations = maxIterations_->value();
  o.images = sensor_->currentIndex() == 1;
  o.window =
      window_->currentIndex() == 1 ? servo::WindowMode::DepthAdapted : servo::WindowMode::Fixed;
  o.noiseGrey = noise_->value();
  return o;
}

void ServoPanel::start() {
  if (job_.isBusy()) return;
  const servo::ServoSimOptions o = simOptions();
  {
    std::lock_guard<std::mutex> lock(shared_->mutex);
    shared_->goalPx.clear();
    shared_->steps.clear();
    shared_->paused = false;
    shared_->stepsGranted = 0;
  }
  pause_->setText(tr("&Pause"));
  shown_ = ServoTrace();
  sceneFramed_ = false;
  sceneClock_.invalidate();
  auto shared = shared_;
  job_.start("servo", [o, shared](ProgressSink& progress, const StopToken& stop) -> JobOutput {
    auto sim = servo::ServoSimulation::create(o);
    if (!sim) return {sim.status(), {}};
    {
      std::lock_guard<std::mutex> lock(shared->mutex);
      shared->goalPx = (*sim)->goalPx();
    }
    const Status st = (*sim)->run(progress, stop, [&shared, &stop](const servo::ServoSimStep& s) {
      {
        std::lock_guard<std::mutex> lock(shared->mutex);
        shared->steps.push_back(s);
      }
      shared->waitWhilePaused(stop);
    });
    auto t = std::make_shared<ServoTrace>();
    t->goalPx = (*sim)->goalPx();
    t->steps = (*sim)->steps();
    t->finished = true;
    t->converged = (*sim)->converged();
    t->iterations = (*sim)->iterations();
    t->finalErrorPx = (*sim)->finalErrorPx();
    t->stopReason = (*sim)->stopReason();
    return {st, std::shared_ptr<const ServoTrace>(std::move(t))};
  });
  image_->setImageSize(o.images ? o.imageSize : 512, o.images ? o.imageSize : 512);
  setRunning(true);
  summary_->setText(tr("Running…"));
  poll_.start();
}

void ServoPanel::stop() {
  if (!job_.isBusy()) return;
  job_.cancel();
  shared_->changed.notify_all();
  summary_->setText(tr("Stopping…"));
}

void ServoPanel::setPaused(bool paused) {
  if (!job_.isBusy()) return;
  {
    std::lock_guard<std::mutex> lock(shared_->mutex);
    shared_->paused = paused;
  }
  shared_->changed.notify_all();
  pause_->setText(paused ? tr("&Resume") : tr("&Pause"));
  step_->setEnabled(paused);
  summary_->setText(paused ? tr("Paused: Step sends one command, Resume goes on.")
                           : tr("Running…"));
}

bool ServoPanel::isPaused() const {
  std::lock_guard<std::mutex> lock(shared_->mutex);
  return shared_->paused;
}

void ServoPanel::stepOnce() {
  if (!job_.isBusy() || !isPaused()) return;
  {
    std::lock_guard<std::mutex> lock(shared_->mutex);
    ++shared_->stepsGranted;
  }
  shared_->changed.notify_all();
}

void ServoPanel::setRunning(bool running) {
  start_->setEnabled(!running);
  stop_->setEnabled(running);
  pause_->setEnabled(running);
  step_->setEnabled(false);
  if (!running) pause_->setText(tr("&Pause"));
}

void ServoPanel::pullTrace() {
  {
    std::lock_guard<std::mutex> lock(shared_->mutex);
    if (shared_->steps.size() == shown_.steps.size()) return;
    shown_.goalPx = shared_->goalPx;
    shown_.steps.insert(shown_.steps.end(),
                        shared_->steps.begin() + static_cast<std::ptrdiff_t>(shown_.steps.size()),
                        shared_->steps.end());
  }
  const auto& last = shown_.steps.back().state;
  summary_->setText((isPaused() ? tr("Paused at iteration %1, ‖s* − s‖ = %2 px: Step sends one "
                                     "command, Resume goes on")
                                : tr("Running: iteration %1, ‖s* − s‖ = %2 px"))
                        .arg(last.iteration)
                        .arg(last.errorNormPx, 0, 'f', 3));
  redraw();
  // The gripper moving in the 3D tab, twice a second while it is shown (framed once per run).
  if (scene_->isVisible() && (!sceneClock_.isValid() || sceneClock_.elapsed() > 500)) {
    scene_->setSnapshot(gripperScene(shown_));
    if (!sceneFramed_) scene_->resetCamera();
    sceneFramed_ = true;
    sceneClock_.restart();
  }
}

void ServoPanel::redraw() {
  std::vector<std::vector<Eigen::Vector2d>> images;
  images.reserve(shown_.steps.size());
  for (const auto& s : shown_.steps) images.push_back(s.state.featuresPx);
  image_->setData(shown_.goalPx, std::move(images));
  errorNorm_->setChart(errorChart(shown_, tolerance_->value()));
  components_->setChart(componentChart(shown_));
}

void ServoPanel::onFinished(const JobOutput& out) {
  poll_.stop();
  setRunning(false);
  const bool cancelled = out.status.code() == StatusCode::Cancelled;
  if (out.value.has_value()) shown_ = *std::any_cast<std::shared_ptr<const ServoTrace>>(out.value);
  redraw();
  scene_->setSnapshot(gripperScene(shown_));  // at the end: a growing scene would re-frame
  scene_->resetCamera();
  if (!out.status && !cancelled) {
    summary_->setText(QString("<span style='color:#b00000'>%1</span>")
                          .arg(QString::fromStdString(out.status.message()).toHtmlEscaped()));
    emit statusMessage(QString::fromStdString(out.status.message()), true);
    emit runFinished(false);
    return;
  }
  const QString verdict = shown_.converged ? tr("<b style='color:#116611'>Converged</b>")
                          : cancelled      ? tr("<b>Stopped by the user</b>")
                                           : tr("<b style='color:#b00000'>Not converged</b>");
  summary_->setText(tr("%1 after %2 iterations (%3 s of robot motion).<br>Final ‖s* − s‖ = "
                       "<b>%4 px</b> (tolerance %5 px).<br>Stop: %6")
                        .arg(verdict)
                        .arg(shown_.iterations)
                        .arg(shown_.iterations * period_->value(), 0, 'f', 1)
                        .arg(shown_.finalErrorPx, 0, 'f', 4)
                        .arg(tolerance_->value(), 0, 'f', 2)
                        .arg(QString::fromStdString(shown_.stopReason).toHtmlEscaped()));
  emit statusMessage(QString("Servo: %1 after %2 iterations, ‖s* − s‖ = %3 px")
                         .arg(shown_.converged ? "converged" : "not converged")
                         .arg(shown_.iterations)
                         .arg(shown_.finalErrorPx, 0, 'f', 4),
                     false);
  emit runFinished(shown_.converged);
}

ServoTrace ServoPanel::trace() const { return shown_; }
QString ServoPanel::summaryText() const { return summary_->text(); }

}  // namespace hew::gui
