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

}  // namespace hew::gui
