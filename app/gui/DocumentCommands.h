#pragma once
// The undoable edits of a SessionDocument; each edits the core Session. An edit that changes
// what a solve used (samples, settings) clears the result and gives it back on undo, so the
// views never show a result computed from other data.

#include "gui/SessionDocument.h"

#include <QUndoCommand>

namespace hew::gui {

// Excludes (with a reason) or includes samples by index.
class SetExcludedCommand : public QUndoCommand {
 public:
  SetExcludedCommand(SessionDocument* doc, std::vector<size_t> indices, bool exclude,
                     std::string reason);
  void redo() override;
  void undo() override;

 private:
  SessionDocument* doc_;
  std::vector<size_t> indices_;
  std::vector<session::SampleState> before_;
  std::vector<std::string> reasons_;
  bool exclude_;
  std::string reason_;
  std::optional<session::CalibrationResult> result_;
};

// Replaces the sample list (add, remove, import, recover): stores both lists.
class SetSamplesCommand : public QUndoCommand {
 public:
  SetSamplesCommand(SessionDocument* doc, std::vector<session::Sample> after, const QString& text);
  void redo() override;
  void undo() override;

 private:
  SessionDocument* doc_;
  std::vector<session::Sample> before_, after_;
  std::optional<session::CalibrationResult> result_;
};

class SetSettingsCommand : public QUndoCommand {
 public:
  SetSettingsCommand(SessionDocument* doc, SolverSettings after, const QString& text);
  void redo() override;
  void undo() override;
  int id() const override { return 1; }
  bool mergeWith(const QUndoCommand* other) override;  // consecutive spin-box steps merge

 private:
  SessionDocument* doc_;
  SolverSettings before_, after_;
  std::optional<session::CalibrationResult> result_;
  bool clearsResult_;
};

// The result of a finished calibration (undo gives back the previous result).
class SetResultCommand : public QUndoCommand {
 public:
  SetResultCommand(SessionDocument* doc, session::CalibrationResult result);
  void redo() override;
  void undo() override;

 private:
  SessionDocument* doc_;
  std::optional<session::CalibrationResult> before_, after_;
};

// New intrinsics (loaded from a file or calibrated) with the samples' target poses estimated
// again with them (session::applyIntrinsics). The result computed with the old intrinsics is
// dropped; undo gives back the old intrinsics, samples and result.
class SetIntrinsicsCommand : public QUndoCommand {
 public:
  // `after`: the samples as applyIntrinsics left them for `camera`.
  SetIntrinsicsCommand(SessionDocument* doc, session::CameraInfo camera,
                       std::vector<session::Sample> after, const QString& text);
  void redo() override;
  void undo() override;

 private:
  SessionDocument* doc_;
  std::optional<session::CameraInfo> before_;
  session::CameraInfo after_;
  std::vector<session::Sample> samplesBefore_, samplesAfter_;
  std::optional<session::CalibrationResult> result_;
};

// The whole session replaced by a recovered autosave (samples, setup and settings, target,
// intrinsics, result, notes): one undoable step.
class RecoverSessionCommand : public QUndoCommand {
 public:
  RecoverSessionCommand(SessionDocument* doc, session::Session recovered);
  void redo() override;
  void undo() override;

 private:
  SessionDocument* doc_;
  session::Session before_, after_;
};

// Pushes a SetIntrinsicsCommand for `camera`; on an error (invalid intrinsics) nothing is
// pushed and the document is unchanged.
Status pushIntrinsics(SessionDocument& doc, session::CameraInfo camera, const QString& text);

}  // namespace hew::gui
