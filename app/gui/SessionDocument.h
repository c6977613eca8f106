#pragma once
// The workbench's document: a thin Qt wrapper around the one session model,
// core/session::Session (its samples, settings and last calibration result), with the undo
// stack and the change signal. Views never edit it directly: they push commands on its
// QUndoStack (DocumentCommands.h), the commands edit the Session, every change emits
// changed() and the views re-read a snapshot (model → view flows one way).
//
// Files: a session (session.json, or a folder holding one) as every command writes it, or a
// folder of robot_poses.csv + camera_poses.csv, imported into a session by core/session.
// Saving writes session.json atomically through core/session.

#include "base/Status.h"
#include "session/Session.h"
#include "widgets/SceneSnapshot.h"
#include "widgets/SnapshotFactory.h"

#include <QObject>
#include <QString>
#include <QUndoStack>

#include <optional>
#include <vector>

namespace hew::gui {

// What the solver panel edits: the session's setup and calibration settings.
struct SolverSettings {
  handeye::Setup setup = handeye::Setup::EyeInHand;
  session::CalibrationSettings calibration;
  bool operator==(const SolverSettings&) const = default;
};

class SessionDocument : public QObject {
  Q_OBJECT
 public:
  explicit SessionDocument(QObject* parent = nullptr);

  const session::Session& session() const { return session_; }
  const std::vector<session::Sample>& samples() const { return session_.samples; }
  SolverSettings settings() const { return {session_.setup, session_.settings}; }
  const std::optional<session::CalibrationResult>& result() const { return session_.result; }
  // The report of the last calibration, or null (not solved, or the solve failed).
  const handeye::HandEyeReport* report() const;
  QString title() const { return title_; }
  QString filePath() const { return filePath_; }
  // Where the session came from: its file once saved or opened, else the CSV folder or
  // easy_handeye file it was imported from; "" for a new session. Names its autosave.
  QString source() const { return source_; }
  // The folder the session's relative image paths start from.
  std::string sessionDir() const;
  QUndoStack* undoStack() { return &undo_; }
  bool isModified() const { return !undo_.isClean(); }
  // Index into report()->results shown in the views; −1 = the recommended one.
  int displayedMethod() const { return displayedMethod_; }
  void setDisplayedMethod(int index);

  // What the views draw (the snapshot input points into this document).
  widgets::SnapshotInput snapshotInput(int selectedSample) const;
  widgets::SceneSnapshot snapshot(int selectedSample) const;

  // Replaces everything with `s` (opened from `sessionFile`, "" for an import that has no
  // file yet; `source`: what it was imported from, else `sessionFile`); clears the undo stack.
  void adopt(session::Session s, const QString& sessionFile, const QString& title = {},
             const QString& source = {});
  // Adopts `s` (the session with one more recorded and prepared sample) as an undoable edit.
  void adoptRecordedSample(session::Session s, const std::string& sampleId);
  Status save(const QString& path);  // atomic; marks clean
  void clear();
  // The files the current result was last exported to ("" when it was not, or when the result
  // changed since): the guided checklist's last step.
  QString exportedTo() const { return exportedTo_; }
  void noteExported(const QString& summary);

  // Mutators used by the undo commands only.
  void setSamplesInternal(std::vector<session::Sample> samples);
  void setSampleStateInternal(size_t index, session::SampleState state, const std::string& reason);
  void setSettingsInternal(const SolverSettings& s);
  void setResultInternal(std::optional<session::CalibrationResult> result);
  void setCameraInternal(std::optional<session::CameraInfo> camera);
  void setSessionInternal(session::Session s);  // the whole session (a recovered autosave)

 signals:
  void changed();
  void modifiedChanged(bool modified);
  void fileChanged(const QString& path);
  // The session was written to `path` (Save, Save As), after fileChanged.
  void saved(const QString& path);

 private:
  session::Session session_;
  QString title_, filePath_, source_;
  int displayedMethod_ = -1;
  QString exportedTo_;
  QUndoStack undo_;
};

// `path` is a session file (JSON with "schema_version") or a folder holding session.json;
// fills the session file's path.
bool isSessionPath(const QString& path, QString* sessionFile);
}  // namespace hew::gui
