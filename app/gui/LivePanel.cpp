#include "gui/LivePanel.h"

#include "geometry/Rotation.h"
#include "geometry/Units.h"
#include "gui/SuggestionText.h"
#include "session/RobotPoseTarget.h"
#include "session/SessionJson.h"

#include <QComboBox>
#include <QCoreApplication>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPainter>
#include <QPointer>
#include <QPushButton>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <cmath>

namespace hew::gui {

namespace {
using geometry::kDegPerRad;
bool dialogsAllowed() { return !qEnvironmentVariableIsSet("HEW_NO_DIALOGS"); }
}  // namespace

LiveImageView::LiveImageView(QWidget* parent) : QWidget(parent) {
  setObjectName("liveImage");
  setMinimumSize(240, 180);
  setAttribute(Qt::WA_OpaquePaintEvent);
}

void LiveImageView::setFrame(const LiveFrame& f) {
  frame_ = f;
  update();
}

void LiveImageView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(40, 42, 46));
  if (frame_.image.isNull()) {
    p.setPen(QColor(200, 200, 200));
    p.drawText(rect(), Qt::AlignCenter,
               tr("No live image: connect a camera (or the simulated cell)"));
    return;
  }
  const QSizeF img = frame_.image.size();
  const double scale = std::min(width() / img.width(), (height() - 22) / img.height());
  const QRectF target(0.5 * (width() - img.width() * scale), 22, img.width() * scale,
                      img.height() * scale);
  p.setRenderHint(QPainter::SmoothPixmapTransform);
  p.drawImage(target, frame_.image);
  const bool found = !frame_.corners.empty();
  if (found) {
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(QPen(QColor(40, 220, 90), 1.5));
    QPolygonF path;
    for (const QPointF& c : frame_.corners) {
      const QPointF q(target.left() + (c.x() + 0.5) * scale, target.top() + (c.y() + 0.5) * scale);
      p.drawEllipse(q, 3.0, 3.0);
      path << q;
    }
    p.setPen(QPen(QColor(40, 220, 90, 140), 1.0));
    p.drawPolyline(path);
  }
  // The banner says at a glance whether this view would make a usable sample.
  p.fillRect(QRect(0, 0, width(), 22), found ? QColor(20, 110, 50) : QColor(150, 30, 30));
  p.setPen(Qt::white);
  p.drawText(QRect(6, 0, width() - 12, 22), Qt::AlignVCenter | Qt::AlignLeft,
             (found ? tr("target in view — ") : tr("TARGET NOT FOUND — ")) + frame_.detection);
  p.drawText(QRect(6, 0, width() - 12, 22), Qt::AlignVCenter | Qt::AlignRight,
             tr("frame %1 · %2 fps").arg(frame_.index).arg(frame_.fps, 0, 'f', 1));
}

LivePanel::LivePanel(SessionDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  setObjectName("livePanel");
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  auto* form = new QFormLayout;
  camera_ = new QComboBox;
  camera_->setObjectName("liveCamera");
  camera_->setEditable(true);
  camera_->addItems({"sim", "aravis:", "v4l2:/dev/video0", "folder:"});
  camera_->setToolTip(
      tr("sim (simulated cell), aravis:ID (GenICam, see arv-tool-0.8), v4l2:/dev/videoN, "
         "folder:DIR (replay)"));
  robot_ = new QComboBox;
  robot_->setObjectName("liveRobot");
  robot_->setEditable(true);
  robot_->addItems({"sim", "tcp://127.0.0.1:30200", "manual"});
  robot_->setToolTip(
      tr("sim, tcp://HOST:PORT (resources/robot-server protocol) or manual (paste poses)"));
  sessionDir_ = new QLineEdit;
  sessionDir_->setObjectName("liveSessionDir");
  sessionDir_->setPlaceholderText(tr("folder for a new session (when none is open)"));
  sessionDir_->setToolTip(
      tr("Where Take sample starts a new session (session.json and the "
         "images) when no session is open"));
  form->addRow(tr("Camera"), camera_);
  form->addRow(tr("Robot"), robot_);
  form->addRow(tr("New session in"), sessionDir_);
  layout->addLayout(form);
  auto* buttons = new QHBoxLayout;
  connect_ = new QPushButton(tr("Connect"));
  connect_->setObjectName("liveConnect");
  connect_->setToolTip(tr("Open the camera and the robot (or close them)"));
  reconnect_ = new QPushButton(tr("Reconnect"));
  reconnect_->setToolTip(tr("Close and reopen both, e.g. after a cable was unplugged"));
  reconnect_->setEnabled(false);
  buttons->addWidget(connect_);
  buttons->addWidget(reconnect_);
  layout->addLayout(buttons);
  status_ = new QLabel(tr("Not connected."));
  status_->setObjectName("liveStatus");
  status_->setWordWrap(true);
  layout->addWidget(status_);
  view_ = new LiveImageView;
  layout->addWidget(view_, 1);
  poseLabel_ = new QLabel(tr("Robot pose: —"));
  poseLabel_->setObjectName("livePose");
  poseLabel_->setWordWrap(true);
  layout->addWidget(poseLabel_);
  nextLabel_ = new QLabel;
  nextLabel_->setObjectName("liveNext");
  nextLabel_->setWordWrap(true);
  layout->addWidget(nextLabel_);
  auto* actions = new QHBoxLayout;
  take_ = new QPushButton(tr("Take sample (F9)"));
  take_->setObjectName("liveTake");
  take_->setEnabled(false);
  take_->setToolTip(
      tr("Record the current frame and robot pose as one sample (atomically), "
         "detect the target in it and add it to the session (undoable)"));
  move_ = new QPushButton(tr("Send simulated arm to the suggestion"));
  move_->setObjectName("liveMove");
  move_->setEnabled(false);
  move_->setToolTip(tr("Simulated cell only: move the virtual arm to the suggested pose"));
  actions->addWidget(take_);
  actions->addWidget(move_);
  layout->addLayout(actions);
  auto* manual = new QHBoxLayout;
  manualPose_ = new QLineEdit;
  manualPose_->setPlaceholderText(tr("manual robot: paste x y z rx ry rz (robot's convention)"));
  manualPose_->setToolTip(
      tr("For a robot without a connection: the pose its pendant shows, in "
         "its own convention"));
  setPose_ = new QPushButton(tr("Set pose"));
  setPose_->setToolTip(tr("Use the pasted pose for the next sample"));
  manual->addWidget(manualPose_, 1);
  manual->addWidget(setPose_);
  layout->addLayout(manual);
  auto* settings = new QHBoxLayout;
  exposure_ = new QDoubleSpinBox;
  exposure_->setRange(0, 1e6);
  exposure_->setSuffix(" µs");
  exposure_->setSpecialValueText(tr("exposure: keep"));
  exposure_->setToolTip(tr("Camera exposure time (0: leave the camera's setting)"));
  gain_ = new QDoubleSpinBox;
  gain_->setRange(-1, 48);
  gain_->setSuffix(" dB");
  gain_->setValue(-1);
  gain_->setSpecialValueText(tr("gain: keep"));
  gain_->setToolTip(tr("Camera gain (−1: leave the camera's setting)"));
  auto* apply = new QPushButton(tr("Apply"));
  apply->setToolTip(tr("Send the exposure and gain to the camera"));
  settings->addWidget(exposure_);
  settings->addWidget(gain_);
  settings->addWidget(apply);
  layout->addLayout(settings);

  connect(connect_, &QPushButton::clicked, this, &LivePanel::connectOrDisconnect);
  connect(reconnect_, &QPushButton::clicked, this, [this] { live_.reconnect(); });
  connect(take_, &QPushButton::clicked, this, &LivePanel::takeSample);
  connect(move_, &QPushButton::clicked, this, &LivePanel::moveSimulatedRobotToSuggestion);
  connect(setPose_, &QPushButton::clicked, this,
          [this] { live_.setManualPose(manualPose_->text()); });
  connect(apply, &QPushButton::clicked, this, [this] {
    acquisition::CameraSettings s;
    if (exposure_->value() > 0) s.exposureUs = exposure_->value();
    if (gain_->value() >= 0) s.gain = gain_->value();
    live_.configureCamera(s);
  });
  connect(&live_, &LiveAcquisition::connected, this, &LivePanel::onConnected);
  connect(&live_, &LiveAcquisition::disconnected, this, [this](const QString& why) {
    status_->setText(tr("Not connected: %1").arg(why));
    connect_->setText(tr("Connect"));
    take_->setEnabled(false);
    move_->setEnabled(false);
    reconnect_->setEnabled(why != tr("disconnected"));
    updateDistance();  // the guided panel has the suggestion again
    emit statusMessage(tr("Live: %1").arg(why), why != tr("disconnected"));
  });
  connect(&live_, &LiveAcquisition::frame, this, [this](const LiveFrame& f) {
    ++frames_;
    lastFound_ = !f.corners.empty();
    view_->setFrame(f);
  });
  connect(&live_, &LiveAcquisition::pose, this, &LivePanel::onPose);
  connect(&live_, &LiveAcquisition::message, this, [this](const QString& t, bool error) {
    emit statusMessage(tr("Live: %1").arg(t), error);
  });
  connect(&live_, &LiveAcquisition::sampleTaken, this,
          [this](std::shared_ptr<session::Session> s, const QString& id, const QString& summary) {
            taking_ = false;
            take_->setEnabled(live_.isConnected());
            doc_->adoptRecordedSample(std::move(*s), id.toStdString());
            documentChanged();  // the next suggestion, before anyone asks for it
            emit statusMessage(tr("Sample %1 recorded (%2)").arg(id, summary), false);
            emit sampleRecorded(id);
          });
  connect(&live_, &LiveAcquisition::sampleRefused, this, [this](const QString& why) {
    taking_ = false;
    take_->setEnabled(live_.isConnected());
    emit statusMessage(tr("Sample refused: %1").arg(why), true);
  });
  documentChanged();
}

LivePanel::~LivePanel() = default;

void LivePanel::showEvent(QShowEvent* e) {
  QWidget::showEvent(e);
  documentChanged();
}

void LivePanel::connectOrDisconnect() {
  if (live_.isConnected()) {
    live_.disconnectSources();
    return;
  }
  std::optional<targets::TargetSpec> target;
  if (doc_->session().target) target = doc_->session().target;
  status_->setText(tr("Connecting…"));
  connect_->setEnabled(false);
  live_.connectSources(camera_->currentText(), robot_->currentText(), target);
}

void LivePanel::onConnected(bool ok, const QString& message, const LiveSourceInfo& info) {
  connect_->setEnabled(true);
  if (!ok) {
    status_->setText(tr("Cannot connect: %1").arg(message));
    emit statusMessage(tr("Live: cannot connect: %1").arg(message), true);
    return;
  }
  info_ = info;
  connect_->setText(tr("Disconnect"));
  reconnect_->setEnabled(true);
  take_->setEnabled(true);
  move_->setEnabled(info.simulated);
  status_->setText(tr("Camera: %1\nRobot: %2").arg(info.cameraDescription, info.robotStatus));
  emit statusMessage(tr("Live: connected"), false);
  documentChanged();
}

void LivePanel::onPose(const LivePose& p) {
  if (!p.ok) {
    poseLabel_->setText(tr("Robot pose: unavailable — %1").arg(p.status));
    pose_.reset();
    updateDistance();
    return;
  }
  pose_ = p;
  const Eigen::Vector3d t = p.baseFromGripper.translation() * 1000.0;
  const auto rpy = geometry::rollPitchYawFromRotation(p.baseFromGripper.rotation());
  poseLabel_->setText(
      tr("Robot base_from_gripper: (%1, %2, %3) mm, roll/pitch/yaw (%4, %5, %6)° — %7")
          .arg(t.x(), 0, 'f', 1)
          .arg(t.y(), 0, 'f', 1)
          .arg(t.z(), 0, 'f', 1)
          .arg(rpy.roll * kDegPerRad, 0, 'f', 2)
          .arg(rpy.pitch * kDegPerRad, 0, 'f', 2)
          .arg(rpy.yaw * kDegPerRad, 0, 'f', 2)
          .arg(p.status.isEmpty() ? tr("ok") : p.status));
  updateDistance();
}

void LivePanel::setRobotConvention(const QString& preset) {
  robotConvention_ = preset;
  updateDistance();
}

void LivePanel::setGuidedOptions(const jobs::GuidedAcquisitionOptions& options) {
  guidedOptions_ = options;
  if (isVisible()) documentChanged();
}

void LivePanel::documentChanged() {
  // The simulated cell's intrinsics stand in until the session has its own.
  jobs::GuidedInput in = jobs::guidedInput(doc_->session(), info_.intrinsics);
  // The policy (a quick estimate of X and the advisor's search) runs in a worker; the
  // newest request wins.
  const int generation = ++adviceGeneration_;
  QPointer<LivePanel> self(this);
  // The continuation's context is the application, not this panel: Qt 6.4 posts it from
  // the pool thread, and a panel destroyed meanwhile (its window closed) left a dangling
  // receiver in the GUI thread's event queue (a crash seen in MainWindowTest). `self` is
  // checked on the GUI thread.
  (void)QtConcurrent::run([in, policy = jobs::GuidedAcquisition(guidedOptions_)] {
    return policy.propose(in);
  }).then(QCoreApplication::instance(), [self, generation, in](const jobs::Proposal& p) {
    if (!self || generation != self->adviceGeneration_) return;
    self->adviceApplied_ = generation;
    self->nominalMount_ = p.mount == jobs::MountSource::Nominal;
    self->proposal_ = p;
    self->proposalInput_ = in;
    self->suggestion_.reset();
    if (p.found()) self->suggestion_ = p.next();
    self->updateDistance();
    emit self->adviceUpdated();
  });
}

void LivePanel::updateDistance() {
  // One suggestion on screen (SuggestionText.h): here while connected, with the distance to go;
  // in the guided panel otherwise.
  if (!live_.isConnected() || !proposal_) {
    nextLabel_->setText(
        tr("Next pose: in the Guided calibration panel; connected, it is shown here with the "
           "distance to go."));
    return;
  }
  SuggestionContext where;
  where.convention = robotConvention_;
  where.rotationSigmaNowDeg = proposalInput_.rotationSigmaDeg;
  if (pose_ && suggestion_ && suggestion_->baseFromGripper) {
    where.baseFromGripperNow = pose_->baseFromGripper;
    const geometry::Rigid3 delta = pose_->baseFromGripper.inverse() * *suggestion_->baseFromGripper;
    const double deg = geometry::axisAngleFromRotation(delta.rotation()).angle * kDegPerRad;
    const double mm = delta.translation().norm() * 1000.0;
    where.distanceToGo =
        tr("Distance to go: %1° / %2 mm%3")
            .arg(deg, 0, 'f', 1)
            .arg(mm, 0, 'f', 1)
            .arg(nominalMount_ ? tr(" (nominal camera mount until the first solve)") : QString());
  }
  nextLabel_->setText(suggestionText(*proposal_, where));
}

QString LivePanel::ensureSessionFile(QString* why) {
  if (!doc_->filePath().isEmpty()) return doc_->filePath();
  // A new live session replaces the window's document: samples not saved to a file (an import,
  // or an untitled session) would be lost without a word.
  if (!doc_->samples().empty()) {
    const size_t n = doc_->samples().size();
    *why = (n == 1 ? tr("this window holds 1 sample") : tr("this window holds %1 samples").arg(n)) +
           tr(" not saved to a file: save them first (File → Save As), and live samples are then "
              "added to that session");
    return {};
  }
  QString dir = sessionDir_->text().trimmed();
  if (dir.isEmpty() && dialogsAllowed())
    dir = QFileDialog::getExistingDirectory(this, tr("Folder for the new live session"));
  if (dir.isEmpty()) {
    *why = tr("choose a folder for the new session (\"New session in\")");
    return {};
  }
  const QString file = QDir(dir).filePath("session.json");
  if (QFileInfo::exists(file)) {
    *why = tr("%1 already holds a session: open it (File → Open) to add samples to it").arg(dir);
    return {};
  }
  if (!QDir().mkpath(dir)) {
    *why = tr("cannot create %1").arg(dir);
    return {};
  }
  session::Session s;
  s.setup = doc_->session().setup;
  if (info_.target) {
    s.target = info_.target;
  } else {
    // The overlay needs a target: a 9×6 chessboard of 25 mm until the session says otherwise.
    targets::TargetSpec chess;
    s.target = chess;
    emit statusMessage(tr("Live: the new session assumes a 9×6 chessboard of 25 mm squares"),
                       false);
  }
  if (info_.intrinsics) s.camera = session::CameraInfo{*info_.intrinsics, "ground-truth", 0.0};
  s.notes = {{"acquired_with",
              {{"camera", camera_->currentText().toStdString()},
               {"robot", robot_->currentText().toStdString()}}}};
  if (Status st = session::saveSession(file.toStdString(), s); !st) {
    *why = QString::fromStdString(st.message());
    return {};
  }
  doc_->adopt(s, file);
  emit sessionCreated(file);
  return file;
}

void LivePanel::takeSample() {
  if (taking_ || !live_.isConnected()) return;
  QString why;
  const QString file = ensureSessionFile(&why);
  if (file.isEmpty()) {
    emit statusMessage(tr("Cannot take a sample: %1").arg(why), true);
    return;
  }
  taking_ = true;
  take_->setEnabled(false);
  emit statusMessage(tr("Taking a sample…"), false);
  live_.takeSample(doc_->session(), file);
}

void LivePanel::moveSimulatedRobotToSuggestion() {
  if (!live_.isSimulated()) return;
  if (!proposal_ || !suggestion_ || !suggestion_->baseFromGripper) {
    emit statusMessage(tr("No suggestion yet: take a first sample"), true);
    return;
  }
  live_.visitSuggestion(jobs::GuidedAcquisition(guidedOptions_), proposalInput_, *proposal_);
}

}  // namespace hew::gui
