#pragma once
// The workbench's document: the samples of a session, their include/exclude state, the
// solver settings and the last solve report. Views never edit it directly: they push
// commands on its QUndoStack (DocumentCommands.h); every change emits changed() and the
// views re-read a snapshot (model → view flows one way).
//
// Files: a folder holding robot_poses.csv + camera_poses.csv (the solve command's CSV
// pose files, as in projects/sample-eye-in-hand), or a workbench document (.hew.json, see
// README "Workbench document"), written atomically with QSaveFile.

#include "base/Status.h"
#include "session/Session.h"
#include "handeye/HandEye.h"
#include "widgets/SceneSnapshot.h"
#include "widgets/SnapshotFactory.h"

#include <QObject>
#include <QString>
#include <QUndoStack>

#include <optional>
#include <vector>

namespace hew::gui {

struct SolverSettings {
  handeye::Setup setup = handeye::Setup::EyeInHand;
  handeye::MotionSet motions = handeye::MotionSet::Auto;
  std::vector<handeye::Method> methods = {handeye::Method::TsaiLenz, handeye::Method::Quaternion,
                                          handeye::Method::Nonlinear, handeye::Method::NonlinearReduced};
  double maxRotationResidualDeg = 0.5;
  double maxTranslationResidualMm = 2.0;
  double invariantAngleToleranceDeg = 1.0;
  double invariantPitchToleranceMm = 10.0;
  bool operator==(const SolverSettings&) const = default;
  handeye::HandEyeOptions toOptions() const;
};

class WorkbenchDocument : public QObject {
  Q_OBJECT
 public:
  explicit WorkbenchDocument(QObject* parent = nullptr);

  const std::vector<widgets::SampleInput>& samples() const { return samples_; }
  const SolverSettings& settings() const { return settings_; }
  const std::optional<handeye::HandEyeReport>& report() const { return report_; }
  const widgets::CameraIntrinsics& camera() const { return camera_; }
  const widgets::TargetLayoutView& target() const { return target_; }
  QString title() const { return title_; }
  QString filePath() const { return filePath_; }
  QUndoStack* undoStack() { return &undo_; }
  bool isModified() const { return !undo_.isClean(); }
  // Index into report()->results shown in the views; −1 = the recommended one.
  int displayedMethod() const { return displayedMethod_; }
  void setDisplayedMethod(int index);

  // The snapshot every view draws.
  widgets::SceneSnapshot snapshot(int selectedSample) const;
  widgets::SnapshotInput snapshotInput(int selectedSample) const;  // (report pointer into this)

  // Replaces everything (a new session); clears the undo stack. A core session
  // (session.json, see CoreSession.h) is prepared here synchronously when it needs
  // detection (the headless report); the GUI prepares it in a worker and calls
  // loadCoreSession().
  Status load(const QString& path);
  Status loadCoreSession(session::Session s, const QString& sessionFile);
  // The core session behind the document, when it was opened from one (saving writes it).
  const std::optional<session::Session>& coreSession() const { return core_; }
  // The core session as saving would write it: the document's exclusions, removals,
  // settings and last result applied.
  session::Session coreSessionToSave() const;
  // Adopts `s` (the session with one more recorded and prepared sample) as an undoable edit.
  void adoptRecordedSample(session::Session s, const std::string& sampleId);
  Status importCsv(const QString& robotCsv, const QString& cameraCsv, std::vector<widgets::SampleInput>* out) const;
  Status save(const QString& path);  // atomic (QSaveFile); marks clean
  QByteArray toJson() const;
  Status fromJson(const QByteArray& data, const QString& baseDir);
  void clear();

  // Mutators used by the undo commands only.
  void setSamplesInternal(std::vector<widgets::SampleInput> samples);
  void setExcludedInternal(size_t index, bool excluded, const std::string& reason);
  void setSettingsInternal(const SolverSettings& s);
  void setReportInternal(std::optional<handeye::HandEyeReport> report);

 signals:
  void changed();
  void modifiedChanged(bool modified);
  void fileChanged(const QString& path);

 private:
  std::vector<widgets::SampleInput> samples_;
  SolverSettings settings_;
  std::optional<handeye::HandEyeReport> report_;
  widgets::CameraIntrinsics camera_;
  widgets::TargetLayoutView target_;
  QString title_, filePath_;
  int displayedMethod_ = -1;
  QUndoStack undo_;
  std::optional<session::Session> core_;
};

// Nominal intrinsics for sessions without any (frusta and the image view need a camera):
// 640×480, f = 600 px. Labelled as nominal in the GUI.
widgets::CameraIntrinsics nominalCamera();

}  // namespace hew::gui
