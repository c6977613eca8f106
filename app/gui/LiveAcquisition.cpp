#include "gui/LiveAcquisition.h"

#include "acquisition/Clock.h"
#include "acquisition/ManualRobot.h"
#include "acquisition/RobotPoseSource.h"
#include "acquisition/SampleRecorder.h"
#include "acquisition/SimulatedCell.h"
#include "geometry/Rotation.h"
#include "jobs/Calibration.h"
#include "jobs/SimulatedCellLink.h"
#include "session/SessionJson.h"
#include "targets/TargetDetector.h"

#include <QElapsedTimer>
#include <QPointer>
#include <QTimer>
#include <opencv2/imgproc.hpp>

namespace hew::gui {

// Lives on the acquisition thread: owns the sources and the detector.
class LiveWorker : public QObject {
  Q_OBJECT
 public:
  std::unique_ptr<acquisition::SimulatedCell> cell;
  std::unique_ptr<acquisition::CameraSource> camera;
  std::unique_ptr<acquisition::RobotPoseSource> robot;
  std::unique_ptr<targets::TargetDetector> detector;
  QTimer* timer = nullptr;
  double fps = 0, lastStamp = 0;
  qint64 lastPosePoll = -1000;
  QElapsedTimer clock;
  bool busy = false;  // a sample is being recorded: the loop yields the sources

  acquisition::CameraSource* cam() { return cell ? &cell->camera() : camera.get(); }
  acquisition::RobotPoseSource* rob() { return cell ? &cell->robot() : robot.get(); }

  void start() {
    if (!timer) {
      timer = new QTimer(this);
      timer->setInterval(0);
      connect(timer, &QTimer::timeout, this, &LiveWorker::tick);
    }
    clock.start();
    timer->start();
  }
  void stop() {
    if (timer) timer->stop();
    cell.reset();
    camera.reset();
    robot.reset();
    detector.reset();
  }

  // Nothing may escape a Qt event handler (Qt aborts): an OpenCV error or std::bad_alloc in
  // a grab or a detection stops the loop with the reason, as a lost camera does.
  void tick() {
    try {
      tickOnce();
    } catch (const std::exception& e) {
      timer->stop();
      emit lost(tr("acquisition stopped: %1. Press Reconnect").arg(QString::fromUtf8(e.what())));
    }
  }

  void tickOnce() {
    if (busy || cam() == nullptr) return;
    acquisition::CameraSource& c = *cam();
    if (!c.connected()) {
      timer->stop();
      emit lost(QString::fromStdString("camera disconnected (" + c.uri() + "): press Reconnect"));
      return;
    }
    auto f = c.grab(0.5);
    if (!f) {
      if (!c.connected()) {
        timer->stop();
        emit lost(QString::fromStdString(f.status().message()));
      }
      return;  // a timeout: try again on the next tick
    }
    LiveFrame out;
    out.index = f->index;
    const double dt = f->stampS - lastStamp;
    if (lastStamp > 0 && dt > 0) fps = fps <= 0 ? 1.0 / dt : 0.8 * fps + 0.2 / dt;
    lastStamp = f->stampS;
    out.fps = fps;
    const cv::Mat& m = f->image;
    if (m.type() == CV_8UC1) {
      out.image =
          QImage(m.data, m.cols, m.rows, static_cast<int>(m.step), QImage::Format_Grayscale8)
              .copy();
    } else if (m.type() == CV_8UC3) {
      cv::Mat rgb;
      cv::cvtColor(m, rgb, cv::COLOR_BGR2RGB);
      out.image =
          QImage(rgb.data, rgb.cols, rgb.rows, static_cast<int>(rgb.step), QImage::Format_RGB888)
              .copy();
    }
    if (detector) {
      const targets::TargetDetection d = detector->detect(m);
      if (d.found) {
        for (const auto& p : d.imagePoints) out.corners.emplace_back(p.x(), p.y());
        out.detection =
            QString("%1: %2 points").arg(QString::fromStdString(d.detector)).arg(d.size());
      } else {
        out.detection =
            QString::fromStdString(d.reason.empty() ? std::string("target not found") : d.reason);
      }
    } else {
      out.detection = tr("no target set: detection off");
    }
    emit frameReady(out);
    if (clock.elapsed() - lastPosePoll >= 50) pollPose();
  }

  void pollPose() {
    lastPosePoll = clock.elapsed();
    acquisition::RobotPoseSource* r = rob();
    if (r == nullptr) return;
    LivePose p;
    auto q = r->currentPose();
    if (q) {
      p.ok = true;
      p.baseFromGripper = q->baseFromGripper;
      p.status = QString::fromStdString(r->status());
    } else {
      p.status = QString::fromStdString(q.status().message());
    }
    emit poseReady(p);
  }

 signals:
  void frameReady(const hew::gui::LiveFrame& f);
  void poseReady(const hew::gui::LivePose& p);
  void lost(const QString& why);
};

namespace {
// From the acquisition thread: runs `f(acquisition)` on the GUI thread, unless the object
// is gone by then.
template <class F>
void onGuiThread(const QPointer<LiveAcquisition>& self, F f) {
  if (!self) return;
  QMetaObject::invokeMethod(
      self.data(),
      [self, f = std::move(f)] {
        if (self) f(self.data());
      },
      Qt::QueuedConnection);
}
// The status bar's line for an action that may fail: `done` or the reason.
void reportOutcome(const QPointer<LiveAcquisition>& self, const Status& st, const QString& done) {
  const QString text = st ? done : QString::fromStdString(st.message());
  const bool error = !st;
  onGuiThread(self, [text, error](LiveAcquisition* a) { emit a->message(text, error); });
}
}  // namespace

LiveAcquisition::LiveAcquisition(QObject* parent) : QObject(parent) {
  qRegisterMetaType<LiveFrame>();
  qRegisterMetaType<LivePose>();
  qRegisterMetaType<LiveSourceInfo>();
  thread_.setObjectName("hew-live");
  worker_ = new LiveWorker();
  worker_->moveToThread(&thread_);
  // The sources are closed on the worker's own thread when its event loop ends (finished is
  // emitted there), then the worker is deleted: shutdown needs no blocking cross-thread call.
  QObject::connect(&thread_, &QThread::finished,
                   [w = worker_] {  // direct: runs on the worker's thread
                     w->stop();
                     delete w;
                   });
  connect(worker_, &LiveWorker::frameReady, this, &LiveAcquisition::frame);
  connect(worker_, &LiveWorker::poseReady, this, &LiveAcquisition::pose);
  // First receiver of connected(): the state isConnected()/isSimulated() report.
  connect(this, &LiveAcquisition::connected, this,
          [this](bool ok, const QString&, const LiveSourceInfo& info) {
            if (!ok) return;
            connected_ = true;
            simulated_ = info.simulated;
          });
  connect(worker_, &LiveWorker::lost, this, [this](const QString& why) { emit disconnected(why); });
  thread_.start();
}

LiveAcquisition::~LiveAcquisition() {
  thread_.quit();
  thread_.wait();  // the worker stops its sources and deletes itself as the thread finishes
}

void LiveAcquisition::connectSources(const QString& cameraUri, const QString& robotUri,
                                     std::optional<targets::TargetSpec> target) {
  LiveWorker* w = worker_;
  const std::string cam = cameraUri.trimmed().toStdString(), rob = robotUri.trimmed().toStdString();
  QPointer<LiveAcquisition> self(this);
  QMetaObject::invokeMethod(
      w,
      [w, cam, rob, target, self] {
        w->stop();
        LiveSourceInfo info;
        auto fail = [&](const std::string& why) {
          onGuiThread(self, [why, info](LiveAcquisition* a) {
            emit a->connected(false, QString::fromStdString(why), info);
          });
        };
        std::optional<targets::TargetSpec> spec = target;
        if (cam == "sim" || rob == "sim") {
          if (cam != rob)
            return fail(
                "the simulated cell gives both the camera and the robot: choose sim for both");
          acquisition::SimulatedCellOptions o =
              acquisition::defaultSimulatedCell(handeye::Setup::EyeInHand);
          if (spec) o.target = *spec;
          o.imageNoisePx = 0.3;
          auto c = acquisition::SimulatedCell::create(o);
          if (!c) return fail(c.status().message());
          w->cell = std::move(*c);
          (void)w->cell->moveTo(w->cell->homePose());
          info.simulated = true;
          info.target = w->cell->options().target;
          info.intrinsics = w->cell->intrinsics();
          spec = info.target;
        } else {
          auto c = acquisition::openCamera(cam);
          if (!c) return fail(c.status().message());
          session::RobotPoseFormat format;
          auto r = acquisition::openRobot(rob, format);
          if (!r) return fail(r.status().message());
          w->camera = std::move(*c);
          w->robot = std::move(*r);
        }
        if (spec) {
          auto d = targets::TargetDetector::create(*spec);
          if (d) w->detector = std::move(*d);
        }
        info.cameraDescription = QString::fromStdString(w->cam()->description());
        info.robotStatus = QString::fromStdString(w->rob()->status());
        w->fps = 0;
        w->lastStamp = 0;
        w->start();
        onGuiThread(self, [info](LiveAcquisition* a) { emit a->connected(true, QString(), info); });
      },
      Qt::QueuedConnection);
}

void LiveAcquisition::disconnectSources() {
  LiveWorker* w = worker_;
  connected_ = false;
  simulated_ = false;
  QMetaObject::invokeMethod(
      w, [w] { w->stop(); }, Qt::QueuedConnection);
  emit disconnected(tr("disconnected"));
}

void LiveAcquisition::reconnect() {
  LiveWorker* w = worker_;
  QPointer<LiveAcquisition> self(this);
  QMetaObject::invokeMethod(
      w,
      [w, self] {
        std::string why;
        if (w->cam() && !w->cam()->connected()) {
          if (Status st = w->cam()->reconnect(); !st) why = st.message();
        }
        if (why.empty() && w->rob() && !w->rob()->connected()) {
          if (Status st = w->rob()->reconnect(); !st) why = st.message();
        }
        if (why.empty() && w->cam()) w->start();
        reportOutcome(self,
                      why.empty() ? Status::ok() : Status::ioError("reconnect failed: " + why),
                      tr("reconnected"));
      },
      Qt::QueuedConnection);
}

void LiveAcquisition::configureCamera(const acquisition::CameraSettings& settings) {
  LiveWorker* w = worker_;
  QPointer<LiveAcquisition> self(this);
  QMetaObject::invokeMethod(
      w,
      [w, settings, self] {
        if (!w->cam()) return;
        const Status st = w->cam()->configure(settings);
        reportOutcome(self, st, tr("camera settings applied"));
      },
      Qt::QueuedConnection);
}

void LiveAcquisition::setManualPose(const QString& text) {
  LiveWorker* w = worker_;
  const std::string t = text.toStdString();
  QPointer<LiveAcquisition> self(this);
  QMetaObject::invokeMethod(
      w,
      [w, t, self] {
        auto* manual = dynamic_cast<acquisition::ManualRobot*>(w->rob());
        Status st = manual ? manual->setPoseText(t)
                           : Status::invalidInput("the robot source is not manual entry");
        if (st) w->pollPose();
        reportOutcome(self, st, tr("robot pose set"));
      },
      Qt::QueuedConnection);
}

void LiveAcquisition::visitSuggestion(const jobs::GuidedAcquisition& policy,
                                      const jobs::GuidedInput& in, const jobs::Proposal& proposal) {
  LiveWorker* w = worker_;
  QPointer<LiveAcquisition> self(this);
  QMetaObject::invokeMethod(
      w,
      [w, policy, in, proposal, self] {
        if (!w->cell || !w->detector) {
          reportOutcome(self,
                        Status::invalidInput(
                            "only the simulated robot can be sent; move a real robot yourself"),
                        {});
          return;
        }
        auto from = w->cell->robot().currentPose();
        if (!from) return reportOutcome(self, from.status(), {});
        jobs::SimulatedCellLink link(*w->cell, *w->detector, 2.0);
        auto visit = policy.visit(in, proposal, link, from->baseFromGripper, StopToken());
        w->pollPose();
        if (!visit) return reportOutcome(self, visit.status(), {});
        const size_t backOffs = visit->reached.rung - proposal.rung;
        const QString note = backOffs == 0
                                 ? QString()
                                 : QString(" (backed off %1 rung(s): %2)")
                                       .arg(backOffs)
                                       .arg(QString::fromStdString(visit->refusals.back()));
        reportOutcome(self, Status::ok(), tr("simulated robot moved") + note);
      },
      Qt::QueuedConnection);
}

void LiveAcquisition::takeSample(const session::Session& s, const QString& sessionFile) {
  LiveWorker* w = worker_;
  const std::string file = sessionFile.toStdString();
  QPointer<LiveAcquisition> self(this);
  auto copy = std::make_shared<session::Session>(s);
  QMetaObject::invokeMethod(
      w,
      [w, copy, file, self] {
        session::Session& s = *copy;
        auto refuse = [&](const std::string& why) {
          onGuiThread(self, [why](LiveAcquisition* a) {
            emit a->sampleRefused(QString::fromStdString(why));
          });
        };
        if (!w->cam() || !w->rob())
          return refuse("not connected: connect a camera and a robot first");
        w->busy = true;
        acquisition::RecorderOptions o;
        auto rec = acquisition::takeSample(s, file, *w->cam(), *w->rob(), o);
        if (!rec) {
          w->busy = false;
          return refuse(rec.status().message());
        }
        // Detect and pose the new sample now (the session on disk already holds it, pending).
        NullProgress progress;
        session::PipelineReport report;
        Status st = jobs::prepareSession(s, file, session::PipelineOptions{}, report, progress,
                                         StopToken());
        if (st) st = session::saveSession(file, s);
        w->busy = false;
        if (!st)
          return refuse("recorded as " + rec->sample.id + " but not detected: " + st.message());
        auto shared = copy;
        const QString id = QString::fromStdString(rec->sample.id);
        QString text = QString("motion during the grab %1 deg / %2 mm")
                           .arg(rec->motionDeg, 0, 'f', 3)
                           .arg(rec->motionMm, 0, 'f', 3);
        if (const session::Sample* smp = shared->find(rec->sample.id);
            smp && smp->state != session::SampleState::Detected)
          text += "; " + QString::fromStdString(smp->reason);
        if (!rec->warning.empty()) text += "; warning: " + QString::fromStdString(rec->warning);
        onGuiThread(self, [shared, id, text](LiveAcquisition* a) {
          emit a->sampleTaken(shared, id, text);
        });
      },
      Qt::QueuedConnection);
}

}  // namespace hew::gui

#include "LiveAcquisition.moc"
