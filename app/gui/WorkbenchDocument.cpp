#include "gui/WorkbenchDocument.h"

#include "cli/HandEyeJson.h"
#include "gui/CoreSession.h"
#include "gui/DocumentCommands.h"
#include "session/SessionJson.h"
#include "session/PoseCsv.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>

#include <nlohmann/json.hpp>

#include <map>

namespace hew::gui {

using nlohmann::json;

handeye::HandEyeOptions SolverSettings::toOptions() const {
  handeye::HandEyeOptions o;
  o.setup = setup;
  o.motions = motions;
  o.methods = methods;
  o.invariantAngleToleranceDeg = invariantAngleToleranceDeg;
  o.invariantPitchToleranceM = invariantPitchToleranceMm / 1000.0;
  return o;
}

widgets::CameraIntrinsics nominalCamera() {
  widgets::CameraIntrinsics k;
  k.known = true;
  k.fx = k.fy = 600;
  k.cx = 320;
  k.cy = 240;
  k.width = 640;
  k.height = 480;
  return k;
}

WorkbenchDocument::WorkbenchDocument(QObject* parent) : QObject(parent) {
  camera_ = nominalCamera();
  connect(&undo_, &QUndoStack::cleanChanged, this, [this](bool clean) { emit modifiedChanged(!clean); });
}

void WorkbenchDocument::setDisplayedMethod(int index) {
  if (index == displayedMethod_) return;
  displayedMethod_ = index;
  emit changed();
}

widgets::SnapshotInput WorkbenchDocument::snapshotInput(int selectedSample) const {
  widgets::SnapshotInput in;
  in.setup = settings_.setup;
  in.title = title_.toStdString();
  in.samples = samples_;
  in.report = report_ ? &*report_ : nullptr;
  in.method = displayedMethod_;
  in.camera = camera_;
  in.target = target_;
  in.maxRotationResidualDeg = settings_.maxRotationResidualDeg;
  in.maxTranslationResidualMm = settings_.maxTranslationResidualMm;
  in.invariantAngleToleranceDeg = settings_.invariantAngleToleranceDeg;
  in.invariantPitchToleranceMm = settings_.invariantPitchToleranceMm;
  in.selectedSample = selectedSample;
  return in;
}

widgets::SceneSnapshot WorkbenchDocument::snapshot(int selectedSample) const {
  return widgets::makeSnapshot(snapshotInput(selectedSample));
}

void WorkbenchDocument::clear() {
  samples_.clear();
  report_.reset();
  settings_ = SolverSettings{};
  camera_ = nominalCamera();
  target_ = widgets::TargetLayoutView{};
  title_.clear();
  filePath_.clear();
  displayedMethod_ = -1;
  core_.reset();
  undo_.clear();
  emit fileChanged(filePath_);
  emit changed();
}

Status WorkbenchDocument::importCsv(const QString& robotCsv, const QString& cameraCsv,
                                    std::vector<widgets::SampleInput>* out) const {
  auto robot = session::readPoseCsv(robotCsv.toStdString(), "robot poses (base_from_gripper)");
  if (!robot) return robot.status();
  auto camera = session::readPoseCsv(cameraCsv.toStdString(), "camera poses (camera_from_target)");
  if (!camera) return camera.status();
  // Pair by id, never by position: a missing camera pose must not shift the pairing.
  std::map<std::string, geometry::Rigid3> cameraById;
  for (const auto& c : *camera) cameraById[c.id] = c.pose;
  out->clear();
  for (const auto& r : *robot) {
    widgets::SampleInput s;
    s.pose.id = r.id;
    s.pose.baseFromGripper = r.pose;
    auto it = cameraById.find(r.id);
    if (it == cameraById.end()) {
      s.rejected = true;
      s.reason = "no camera pose with this id in " + QFileInfo(cameraCsv).fileName().toStdString();
    } else {
      s.pose.cameraFromTarget = it->second;
    }
    out->push_back(std::move(s));
  }
  if (out->empty()) return Status::invalidInput("the robot pose file has no samples");
  return Status::ok();
}

Status WorkbenchDocument::load(const QString& path) {
  QFileInfo info(path);
  if (!info.exists()) return Status::ioError("no such file or folder: " + path.toStdString());
  std::vector<widgets::SampleInput> samples;
  QString sessionFile;
  if (isCoreSessionPath(path, &sessionFile)) {
    NullProgress progress;
    std::string summary;
    auto prepared = prepareCoreSession(sessionFile.toStdString(), progress, StopToken(), &summary);
    if (!prepared) return prepared.status();
    return loadCoreSession(std::move(*prepared), sessionFile);
  }
  if (info.isDir()) {
    QDir dir(path);
    const QString robot = dir.filePath("robot_poses.csv"), camera = dir.filePath("camera_poses.csv");
    if (!QFileInfo::exists(robot) || !QFileInfo::exists(camera))
      return Status::invalidInput("the folder " + path.toStdString() +
                                  " holds no robot_poses.csv and camera_poses.csv (nor a session file)");
    if (Status st = importCsv(robot, camera, &samples); !st) return st;
    clear();
    samples_ = std::move(samples);
    title_ = info.fileName();
    filePath_.clear();  // a folder of CSV files is imported; saving asks for a document name
  } else {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return Status::ioError("cannot read " + path.toStdString());
    const QByteArray data = f.readAll();
    WorkbenchDocument probe;
    if (Status st = probe.fromJson(data, info.absolutePath()); !st) return st;
    clear();
    if (Status st = fromJson(data, info.absolutePath()); !st) return st;
    filePath_ = info.absoluteFilePath();
  }
  undo_.clear();
  undo_.setClean();
  emit fileChanged(filePath_);
  emit changed();
  return Status::ok();
}

static json rigidJson(const geometry::Rigid3& t) { return cli::rigidToJson(t); }

static bool rigidFromJson(const json& j, geometry::Rigid3* out, std::string* why) {
  if (!j.is_array() || j.size() != 16) {
    *why = "expected 16 numbers (row-major 4x4)";
    return false;
  }
  std::array<double, 16> v{};
  for (size_t i = 0; i < 16; ++i) {
    if (!j[i].is_number()) {
      *why = "element " + std::to_string(i) + " is not a number";
      return false;
    }
    v[i] = j[i].get<double>();
  }
  *out = geometry::Rigid3::fromRowMajor(v);
  return geometry::isValidRigid(out->matrix(), 1e-6, why);
}

QByteArray WorkbenchDocument::toJson() const {
  json j;
  j["format"] = "handeye-workbench-document";
  j["version"] = 1;
  j["title"] = title_.toStdString();
  j["setup"] = handeye::setupName(settings_.setup);
  j["camera"] = {{"fx", camera_.fx}, {"fy", camera_.fy}, {"cx", camera_.cx}, {"cy", camera_.cy},
                 {"width", camera_.width}, {"height", camera_.height}};
  j["target"] = {{"type", target_.type}, {"cols", target_.cols}, {"rows", target_.rows}, {"square_m", target_.squareM}};
  json methods = json::array();
  for (auto m : settings_.methods) methods.push_back(handeye::methodName(m));
  j["solver"] = {{"motion_set", handeye::motionSetName(settings_.motions)},
                 {"methods", methods},
                 {"max_rotation_residual_deg", settings_.maxRotationResidualDeg},
                 {"max_translation_residual_mm", settings_.maxTranslationResidualMm},
                 {"invariant_angle_tolerance_deg", settings_.invariantAngleToleranceDeg},
                 {"invariant_pitch_tolerance_mm", settings_.invariantPitchToleranceMm}};
  json samples = json::array();
  for (const auto& s : samples_) {
    json e = {{"id", s.pose.id}, {"base_from_gripper", rigidJson(s.pose.baseFromGripper)},
              {"excluded", s.excluded}, {"rejected", s.rejected}, {"reason", s.reason}};
    if (!s.rejected) e["camera_from_target"] = rigidJson(s.pose.cameraFromTarget);
    if (!s.imagePath.empty()) e["image"] = s.imagePath;
    samples.push_back(e);
  }
  j["samples"] = samples;
  // The last result, for the record (re-solved on load: solving takes milliseconds).
  if (report_) j["result"] = cli::handEyeReportToJson(*report_, settings_.toOptions());
  return QByteArray::fromStdString(j.dump(2));
}

Status WorkbenchDocument::fromJson(const QByteArray& data, const QString& baseDir) {
  json j = json::parse(data.toStdString(), nullptr, false);
  if (j.is_discarded()) return Status::invalidInput("the document is not valid JSON");
  if (!j.is_object() || j.value("format", "") != "handeye-workbench-document")
    return Status::invalidInput("not a workbench document (\"format\": \"handeye-workbench-document\" missing)");
  if (j.value("version", 0) != 1)
    return Status::invalidInput("unsupported workbench document version " + std::to_string(j.value("version", 0)));
  try {
    title_ = QString::fromStdString(j.value("title", ""));
    handeye::Setup setup;
    if (!handeye::parseSetup(j.value("setup", "eye-in-hand"), &setup))
      return Status::invalidInput("unknown setup " + j.value("setup", std::string()));
    settings_ = SolverSettings{};
    settings_.setup = setup;
    if (j.contains("camera")) {
      const auto& c = j["camera"];
      camera_.known = true;
      camera_.fx = c.value("fx", 600.0);
      camera_.fy = c.value("fy", 600.0);
      camera_.cx = c.value("cx", 320.0);
      camera_.cy = c.value("cy", 240.0);
      camera_.width = c.value("width", 640);
      camera_.height = c.value("height", 480);
    }
    if (j.contains("target")) {
      const auto& t = j["target"];
      target_.type = t.value("type", "chessboard");
      target_.cols = t.value("cols", 9);
      target_.rows = t.value("rows", 6);
      target_.squareM = t.value("square_m", 0.025);
      target_.points.clear();
    }
    if (j.contains("solver")) {
      const auto& s = j["solver"];
      handeye::MotionSet ms;
      if (handeye::parseMotionSet(s.value("motion_set", "auto"), &ms)) settings_.motions = ms;
      if (s.contains("methods")) {
        settings_.methods.clear();
        for (const auto& m : s["methods"]) {
          handeye::Method method;
          if (m.is_string() && handeye::parseMethod(m.get<std::string>(), &method)) settings_.methods.push_back(method);
        }
      }
      settings_.maxRotationResidualDeg = s.value("max_rotation_residual_deg", 0.5);
      settings_.maxTranslationResidualMm = s.value("max_translation_residual_mm", 2.0);
      settings_.invariantAngleToleranceDeg = s.value("invariant_angle_tolerance_deg", 1.0);
      settings_.invariantPitchToleranceMm = s.value("invariant_pitch_tolerance_mm", 10.0);
    }
    samples_.clear();
    std::map<std::string, int> seen;
    for (const auto& e : j.value("samples", json::array())) {
      widgets::SampleInput s;
      s.pose.id = e.value("id", "");
      if (s.pose.id.empty()) return Status::invalidInput("a sample has no id");
      if (seen[s.pose.id]++ > 0) return Status::invalidInput("sample id " + s.pose.id + " appears twice");
      std::string why;
      if (!e.contains("base_from_gripper") || !rigidFromJson(e["base_from_gripper"], &s.pose.baseFromGripper, &why))
        return Status::invalidInput("sample " + s.pose.id + ": base_from_gripper: " + why);
      s.rejected = e.value("rejected", false);
      if (!s.rejected) {
        if (!e.contains("camera_from_target") ||
            !rigidFromJson(e["camera_from_target"], &s.pose.cameraFromTarget, &why))
          return Status::invalidInput("sample " + s.pose.id + ": camera_from_target: " + why);
      }
      s.excluded = e.value("excluded", false);
      s.reason = e.value("reason", "");
      if (e.contains("image")) {
        const QString p = QString::fromStdString(e["image"].get<std::string>());
        s.imagePath = QDir(baseDir).filePath(p).toStdString();
      }
      samples_.push_back(std::move(s));
    }
  } catch (const json::exception& e) {
    return Status::invalidInput(std::string("malformed workbench document: ") + e.what());
  }
  report_.reset();
  displayedMethod_ = -1;
  return Status::ok();
}

Status WorkbenchDocument::loadCoreSession(session::Session s, const QString& sessionFile) {
  const QFileInfo info(sessionFile);
  CoreSessionView v = viewOfCoreSession(s, info.absolutePath());
  clear();
  samples_ = std::move(v.samples);
  settings_.setup = v.setup;
  if (v.camera.known) camera_ = v.camera;
  target_ = v.target;
  // The workbench's own settings ride in the session's free notes.
  if (s.notes.is_object() && s.notes.contains("workbench")) {
    const auto& w = s.notes["workbench"];
    settings_.maxRotationResidualDeg = w.value("max_rotation_residual_deg", settings_.maxRotationResidualDeg);
    settings_.maxTranslationResidualMm = w.value("max_translation_residual_mm", settings_.maxTranslationResidualMm);
    handeye::MotionSet ms;
    if (handeye::parseMotionSet(w.value("motion_set", std::string("auto")), &ms)) settings_.motions = ms;
  }
  title_ = info.dir().dirName();
  filePath_ = info.absoluteFilePath();
  core_ = std::move(s);
  undo_.clear();
  undo_.setClean();
  emit fileChanged(filePath_);
  emit changed();
  return Status::ok();
}

session::Session WorkbenchDocument::coreSessionToSave() const {
  session::Session out = core_ ? *core_ : session::Session{};
  out.setup = settings_.setup;
  std::map<std::string, const widgets::SampleInput*> byId;
  for (const auto& s : samples_) byId[s.pose.id] = &s;
  std::vector<session::Sample> kept;
  for (auto smp : out.samples) {
    auto it = byId.find(smp.id);
    if (it == byId.end()) continue;  // removed in the workbench
    const widgets::SampleInput& d = *it->second;
    if (d.excluded) {
      smp.state = session::SampleState::Excluded;
      smp.reason = d.reason.empty() ? "excluded in the workbench" : d.reason;
    } else if (smp.state == session::SampleState::Excluded) {
      smp.state = smp.pose ? session::SampleState::Detected : session::SampleState::Pending;
      smp.reason.clear();
    }
    kept.push_back(std::move(smp));
  }
  out.samples = std::move(kept);
  if (!out.notes.is_object()) out.notes = json::object();
  out.notes["workbench"] = {{"max_rotation_residual_deg", settings_.maxRotationResidualDeg},
                            {"max_translation_residual_mm", settings_.maxTranslationResidualMm},
                            {"motion_set", handeye::motionSetName(settings_.motions)}};
  if (report_) out.result = cli::handEyeReportToJson(*report_, settings_.toOptions());
  return out;
}

void WorkbenchDocument::adoptRecordedSample(session::Session s, const std::string& sampleId) {
  const QString dir = QFileInfo(filePath_).absolutePath();
  CoreSessionView v = viewOfCoreSession(s, dir);
  if (v.camera.known) camera_ = v.camera;
  if (!v.target.points.empty()) target_ = v.target;
  std::vector<widgets::SampleInput> next = samples_;
  for (auto& in : v.samples)
    if (in.pose.id == sampleId) next.push_back(in);
  // Keep the recorded sample in the core session even if the add is undone: the file on
  // disk already holds it; saving writes the document's view (an undone add is removed).
  if (core_) {
    for (const auto& smp : s.samples)
      if (smp.id == sampleId) core_->samples.push_back(smp);
    if (s.camera) core_->camera = s.camera;
  } else {
    core_ = std::move(s);
  }
  undo_.push(new SetSamplesCommand(this, std::move(next), tr("Take sample %1").arg(QString::fromStdString(sampleId))));
}

Status WorkbenchDocument::save(const QString& path) {
  if (core_ && !path.endsWith(".hew.json", Qt::CaseInsensitive)) {
    // A core session is written back as one (atomically, by core/session).
    if (Status st = session::saveSession(path.toStdString(), coreSessionToSave()); !st) return st;
    filePath_ = QFileInfo(path).absoluteFilePath();
    undo_.setClean();
    emit fileChanged(filePath_);
    return Status::ok();
  }
  QSaveFile f(path);
  if (!f.open(QIODevice::WriteOnly)) return Status::ioError("cannot write " + path.toStdString() + ": " + f.errorString().toStdString());
  f.write(toJson());
  if (!f.commit()) return Status::ioError("cannot write " + path.toStdString() + ": " + f.errorString().toStdString());
  filePath_ = QFileInfo(path).absoluteFilePath();
  if (title_.isEmpty()) title_ = QFileInfo(path).completeBaseName();
  undo_.setClean();
  emit fileChanged(filePath_);
  return Status::ok();
}

void WorkbenchDocument::setSamplesInternal(std::vector<widgets::SampleInput> samples) {
  samples_ = std::move(samples);
  emit changed();
}

void WorkbenchDocument::setExcludedInternal(size_t index, bool excluded, const std::string& reason) {
  if (index >= samples_.size()) return;
  samples_[index].excluded = excluded;
  samples_[index].reason = excluded ? reason : std::string();
  emit changed();
}

void WorkbenchDocument::setSettingsInternal(const SolverSettings& s) {
  settings_ = s;
  emit changed();
}

void WorkbenchDocument::setReportInternal(std::optional<handeye::HandEyeReport> report) {
  report_ = std::move(report);
  if (!report_) displayedMethod_ = -1;
  emit changed();
}

}  // namespace hew::gui
