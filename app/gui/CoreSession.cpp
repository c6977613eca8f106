#include "gui/CoreSession.h"

#include "session/SessionJson.h"
#include "session/SessionPipeline.h"
#include "targets/TargetLayout.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>

#include <nlohmann/json.hpp>

namespace hew::gui {

bool isCoreSessionPath(const QString& path, QString* sessionFile) {
  QFileInfo info(path);
  QString file;
  if (info.isDir()) {
    file = QDir(path).filePath("session.json");
    if (!QFileInfo::exists(file)) return false;
  } else if (info.isFile() && path.endsWith(".json", Qt::CaseInsensitive) && !path.endsWith(".hew.json")) {
    file = info.absoluteFilePath();
  } else {
    return false;
  }
  QFile f(file);
  if (!f.open(QIODevice::ReadOnly)) return false;
  // Only the head is needed to tell a session ("schema_version") from other JSON.
  const auto j = nlohmann::json::parse(f.readAll().toStdString(), nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("schema_version") || !j.contains("samples")) return false;
  if (sessionFile) *sessionFile = QFileInfo(file).absoluteFilePath();
  return true;
}

bool needsPreparation(const session::Session& s) {
  for (const auto& smp : s.samples) {
    if (smp.state == session::SampleState::Pending) return true;
    if (smp.state == session::SampleState::Detected && !smp.pose) return true;
  }
  return false;
}

Status prepareCoreSession(session::Session& s, const std::string& sessionFile, ProgressSink& progress,
                          const StopToken& stop, std::string* summary) {
  if (!needsPreparation(s)) return Status::ok();
  if (!s.target)
    return Status::invalidInput("the session has samples to detect but no target: set the target "
                                "(handeye-workbench detect SESSION --target ...) and open it again");
  session::PipelineOptions o;
  session::PipelineReport r;
  if (Status st = session::detectSession(s, sessionFile, o, r, progress, stop); !st) return st;
  if (stop.stopRequested()) return Status::cancelled("cancelled");
  if (Status st = session::ensureIntrinsics(s, o, r); !st) return st;
  if (Status st = session::estimatePoses(s, o, r); !st) return st;
  session::countStates(s, r);
  if (summary) {
    *summary = std::to_string(r.detected) + " detected, " + std::to_string(r.rejected) + " rejected, " +
               std::to_string(r.excluded) + " excluded";
    if (r.intrinsicsCalibrated) *summary += "; intrinsics calibrated (RMS " + std::to_string(r.intrinsicsRmsPx) + " px)";
    for (const auto& m : r.messages) *summary += "\n" + m;
  }
  return Status::ok();
}

Expected<session::Session> prepareCoreSession(const std::string& sessionFile, ProgressSink& progress,
                                              const StopToken& stop, std::string* summary) {
  auto s = session::loadSession(sessionFile);
  if (!s) return s.status();
  session::Session out = std::move(*s);
  if (Status st = prepareCoreSession(out, sessionFile, progress, stop, summary); !st) return st;
  return out;
}

CoreSessionView viewOfCoreSession(const session::Session& s, const QString& sessionDir) {
  CoreSessionView v;
  v.setup = s.setup;
  if (s.camera) {
    const auto& k = s.camera->intrinsics;
    v.camera.known = true;
    v.camera.fx = k.fx;
    v.camera.fy = k.fy;
    v.camera.cx = k.cx;
    v.camera.cy = k.cy;
    v.camera.width = k.width;
    v.camera.height = k.height;
  }
  if (s.target) {
    v.target.type = targets::targetTypeName(s.target->type);
    v.target.cols = s.target->cols;
    v.target.rows = s.target->rows;
    v.target.squareM = s.target->squareSize;
    if (auto layout = targets::makeLayout(*s.target)) v.target.points = layout->points;
  }
  const QDir dir(sessionDir);
  for (const auto& smp : s.samples) {
    widgets::SampleInput in;
    in.pose.id = smp.id;
    in.pose.baseFromGripper = smp.baseFromGripper;
    if (!smp.image.empty()) in.imagePath = dir.filePath(QString::fromStdString(smp.image)).toStdString();
    if (smp.detection && smp.detection->found) in.detectedCorners = smp.detection->imagePoints;
    in.reason = smp.reason;
    switch (smp.state) {
      case session::SampleState::Detected:
        if (smp.pose) {
          in.pose.cameraFromTarget = smp.pose->cameraFromTarget;
        } else {
          in.rejected = true;
          in.reason = "no camera pose for this image";
        }
        break;
      case session::SampleState::Excluded:
        in.excluded = true;
        if (smp.pose) in.pose.cameraFromTarget = smp.pose->cameraFromTarget;
        else in.rejected = true;
        break;
      case session::SampleState::Rejected:
      case session::SampleState::Pending:
        in.rejected = true;
        if (in.reason.empty()) in.reason = "not detected yet";
        break;
    }
    v.samples.push_back(std::move(in));
  }
  return v;
}

}  // namespace hew::gui
