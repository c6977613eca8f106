#pragma once
// The undoable edits of a WorkbenchDocument. An edit that changes what a solve used
// (samples, settings) clears the result and gives it back on undo, so the views never
// show a result computed from other data.

#include "gui/WorkbenchDocument.h"

#include <QUndoCommand>

namespace hew::gui {

class SetExcludedCommand : public QUndoCommand {
 public:
  SetExcludedCommand(WorkbenchDocument* doc, std::vector<size_t> indices, bool exclude, std::string reason);
  void redo() override;
  void undo() override;

 private:
  WorkbenchDocument* doc_;
  std::vector<size_t> indices_;
  std::vector<bool> before_;
  std::vector<std::string> reasons_;
  bool exclude_;
  std::string reason_;
  std::optional<handeye::HandEyeReport> report_;
};

// Replaces the sample list (add, remove, import): stores both lists.
class SetSamplesCommand : public QUndoCommand {
 public:
  SetSamplesCommand(WorkbenchDocument* doc, std::vector<widgets::SampleInput> after, const QString& text);
  void redo() override;
  void undo() override;

 private:
  WorkbenchDocument* doc_;
  std::vector<widgets::SampleInput> before_, after_;
  std::optional<handeye::HandEyeReport> report_;
};

class SetSettingsCommand : public QUndoCommand {
 public:
  SetSettingsCommand(WorkbenchDocument* doc, SolverSettings after, const QString& text);
  void redo() override;
  void undo() override;
  int id() const override { return 1; }
  bool mergeWith(const QUndoCommand* other) override;  // consecutive spin-box steps merge

 private:
  WorkbenchDocument* doc_;
  SolverSettings before_, after_;
  std::optional<handeye::HandEyeReport> report_;
  bool clearsResult_;
};

// The result of a finished solve (undo gives back the previous result).
class SetResultCommand : public QUndoCommand {
 public:
  SetResultCommand(WorkbenchDocument* doc, handeye::HandEyeReport report);
  void redo() override;
  void undo() override;

 private:
  WorkbenchDocument* doc_;
  std::optional<handeye::HandEyeReport> before_, after_;
};

}  // namespace hew::gui
