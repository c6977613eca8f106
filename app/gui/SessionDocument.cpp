#include "gui/SessionDocument.h"

#include "gui/DocumentCommands.h"
#include "session/SessionJson.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <nlohmann/json.hpp>

namespace hew::gui {

SessionDocument::SessionDocument(QObject* parent) : QObject(parent) {
  connect(&undo_, &QUndoStack::cleanChanged, this,
          [this](bool clean) { emit modifiedChanged(!clean); });
}

const handeye::HandEyeReport* SessionDocument::report() const {
  return session_.result && session_.result->report ? &*session_.result->report : nullptr;
}

std::string SessionDocument::sessionDir() const {
  return filePath_.isEmpty() ? std::string() : QFileInfo(filePath_).absolutePath().toStdString();
}

void SessionDocument::setDisplayedMethod(int index) {
  if (index == displayedMethod_) return;
  displayedMethod_ = index;
  emit changed();
}

widgets::SnapshotInput SessionDocument::snapshotInput(int selectedSample) const {
  widgets::SnapshotInput in;
  in.session = &session_;
  in.sessionDir = sessionDir();
  in.title = title_.toStdString();
  in.result = session_.result ? &*session_.result : nullptr;
  in.method = displayedMethod_;
  in.selectedSample = selectedSample;
  return in;
}

widgets::SceneSnapshot SessionDocument::snapshot(int selectedSample) const {
  return widgets::makeSnapshot(snapshotInput(selectedSample));
}

void SessionDocument::clear() {
  session_ = session::Session{};
  title_.clear();
  filePath_.clear();
  source_.clear();
  displayedMethod_ = -1;
  undo_.clear();
  emit fileChanged(filePath_);
  emit changed();
}

void SessionDocument::adopt(session::Session s, const QString& sessionFile, const QString& title,
                            const QString& source) {
  session_ = std::move(s);
  filePath_ = sessionFile.isEmpty() ? QString() : QFileInfo(sessionFile).absoluteFilePath();
  source_ = !source.isEmpty() ? QFileInfo(source).absoluteFilePath() : filePath_;
  title_ = !title.isEmpty() ? title : QFileInfo(sessionFile).dir().dirName();
  displayedMethod_ = -1;
  undo_.clear();
  undo_.setClean();
  emit fileChanged(filePath_);
  emit changed();
}

void SessionDocument::adoptRecordedSample(session::Session s, const std::string& sampleId) {
  std::vector<session::Sample> next = session_.samples;
  for (const auto& smp : s.samples)
    if (smp.id == sampleId) next.push_back(smp);
  if (s.camera && !session_.camera) session_.camera = s.camera;
  if (s.target && !session_.target) session_.target = s.target;
  undo_.push(new SetSamplesCommand(this, std::move(next),
                                   tr("Take sample %1").arg(QString::fromStdString(sampleId))));
}

Status SessionDocument::save(const QString& path) {
  QString file = path;
  if (QFileInfo(path).isDir()) file = QDir(path).filePath("session.json");
  if (Status st = session::saveSession(file.toStdString(), session_); !st) return st;
  filePath_ = QFileInfo(file).absoluteFilePath();
  source_ = filePath_;
  if (title_.isEmpty()) title_ = QFileInfo(file).dir().dirName();
  undo_.setClean();
  emit fileChanged(filePath_);
  emit saved(filePath_);
  return Status::ok();
}

void SessionDocument::setSamplesInternal(std::vector<session::Sample> samples) {
  session_.samples = std::move(samples);
  emit changed();
}

void SessionDocument::setSampleStateInternal(size_t index, session::SampleState state,
                                             const std::string& reason) {
  if (index >= session_.samples.size()) return;
  session_.samples[index].state = state;
  session_.samples[index].reason = reason;
  emit changed();
}

void SessionDocument::setSettingsInternal(const SolverSettings& s) {
  session_.setup = s.setup;
  session_.settings = s.calibration;
  emit changed();
}

void SessionDocument::setResultInternal(std::optional<session::CalibrationResult> result) {
  session_.result = std::move(result);
  if (!session_.result) displayedMethod_ = -1;
  exportedTo_.clear();
  emit changed();
}

void SessionDocument::noteExported(const QString& summary) {
  exportedTo_ = summary;
  emit changed();
}

void SessionDocument::setCameraInternal(std::optional<session::CameraInfo> camera) {
  session_.camera = std::move(camera);
  emit changed();
}

void SessionDocument::setSessionInternal(session::Session s) {
  session_ = std::move(s);
  displayedMethod_ = -1;
  exportedTo_.clear();
  emit changed();
}

bool isSessionPath(const QString& path, QString* sessionFile) {
  QFileInfo info(path);
  QString file;
  if (info.isDir()) {
    file = QDir(path).filePath("session.json");
    if (!QFileInfo(file).isFile()) return false;
  } else if (info.isFile() && path.endsWith(".json", Qt::CaseInsensitive)) {
    file = info.absoluteFilePath();
  } else {
    return false;
  }
  if (sessionFile) *sessionFile = QFileInfo(file).absoluteFilePath();
  return true;
}

}  // namespace hew::gui
