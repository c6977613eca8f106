#pragma once
// The live sources of the workbench (issue 7) on their own thread: a camera and a robot
// pose source (core/acquisition), grabbed and polled continuously, the target detected on
// every frame for the overlay, and "take sample" (core/acquisition/SampleRecorder) followed
// by the detection and pose of the new sample. The GUI thread only receives frames, poses
// and recorded sessions through queued signals; it never waits on a device.

#include "acquisition/CameraSource.h"
#include "geometry/Rigid3.h"
#include "jobs/GuidedAcquisition.h"
#include "session/Session.h"

#include <QImage>
#include <QObject>
#include <QPointF>
#include <QThread>

#include <memory>
#include <optional>
#include <vector>

namespace hew::gui {

struct LiveFrame {
  QImage image;
  std::vector<QPointF> corners;  // detected target points (pixels), empty when not found
  QString detection;             // "9×6 chessboard, 54 corners" or why it was not found
  double fps = 0;
  quint64 index = 0;
};

struct LivePose {
  geometry::Rigid3 baseFromGripper;
  QString status;
  bool ok = false;
};

// What a connection gives the session when it has none yet.
struct LiveSourceInfo {
  QString cameraDescription, robotStatus;
  std::optional<targets::TargetSpec> target;           // the simulated cell's
  std::optional<camera::CameraIntrinsics> intrinsics;  // the simulated cell's (ground truth)
  bool simulated = false;
};

class LiveWorker;

class LiveAcquisition : public QObject {
  Q_OBJECT
 public:
  explicit LiveAcquisition(QObject* parent = nullptr);
  ~LiveAcquisition() override;

  // "sim" (both) or a camera URI (aravis:, v4l2:, folder:) and a robot URI (tcp://, manual).
  // `target` drives the overlay's detector (the session's target, when it has one).
  void connectSources(const QString& cameraUri, const QString& robotUri,
                      std::optional<targets::TargetSpec> target);
  void disconnectSources();
  void reconnect();
  void configureCamera(const acquisition::CameraSettings& settings);
  void setManualPose(const QString& text);
  // Simulated cell only (a real robot is never commanded): sends the virtual arm to
  // `proposal` (of `policy` for `in`) and previews, backing off down the policy's ladder
  // when the pose is refused or the target is not seen (GuidedAcquisition::visit).
  void visitSuggestion(const jobs::GuidedAcquisition& policy, const jobs::GuidedInput& in,
                       const jobs::Proposal& proposal);
  // Records one sample into a copy of `s` (saved at `sessionFile`), then detects it and
  // estimates its pose; sampleTaken delivers the session with it.
  void takeSample(const session::Session& s, const QString& sessionFile);
  bool isConnected() const { return connected_; }
  bool isSimulated() const { return simulated_; }

 signals:
  void connected(bool ok, const QString& message, const hew::gui::LiveSourceInfo& info);
  void disconnected(const QString& why);
  void frame(const hew::gui::LiveFrame& frame);
  void pose(const hew::gui::LivePose& pose);
  void message(const QString& text, bool error);
  void sampleTaken(std::shared_ptr<hew::session::Session> session, const QString& id,
                   const QString& summary);
  void sampleRefused(const QString& why);

 private:
  QThread thread_;
  LiveWorker* worker_ = nullptr;
  bool connected_ = false, simulated_ = false;
};

}  // namespace hew::gui

Q_DECLARE_METATYPE(hew::gui::LiveFrame)
Q_DECLARE_METATYPE(hew::gui::LivePose)
Q_DECLARE_METATYPE(hew::gui::LiveSourceInfo)
