#include "gui/DocumentCommands.h"

namespace hew::gui {

SetExcludedCommand::SetExcludedCommand(WorkbenchDocument* doc, std::vector<size_t> indices, bool exclude,
                                       std::string reason)
    : doc_(doc), indices_(std::move(indices)), exclude_(exclude), reason_(std::move(reason)) {
  for (size_t i : indices_) {
    before_.push_back(i < doc->samples().size() && doc->samples()[i].excluded);
    reasons_.push_back(i < doc->samples().size() ? doc->samples()[i].reason : std::string());
  }
  report_ = doc->report();
  const QString what = indices_.size() == 1 && indices_[0] < doc->samples().size()
                           ? QString::fromStdString(doc->samples()[indices_[0]].pose.id)
                           : QString("%1 samples").arg(indices_.size());
  setText((exclude ? QObject::tr("Exclude %1") : QObject::tr("Include %1")).arg(what));
}

void SetExcludedCommand::redo() {
  for (size_t i : indices_) doc_->setExcludedInternal(i, exclude_, reason_);
  doc_->setReportInternal(std::nullopt);
}

void SetExcludedCommand::undo() {
  for (size_t k = 0; k < indices_.size(); ++k) {
    doc_->setExcludedInternal(indices_[k], before_[k], reasons_[k]);
  }
  doc_->setReportInternal(report_);
}

SetSamplesCommand::SetSamplesCommand(WorkbenchDocument* doc, std::vector<widgets::SampleInput> after,
                                     const QString& text)
    : doc_(doc), before_(doc->samples()), after_(std::move(after)), report_(doc->report()) {
  setText(text);
}

void SetSamplesCommand::redo() {
  doc_->setSamplesInternal(after_);
  doc_->setReportInternal(std::nullopt);
}

void SetSamplesCommand::undo() {
  doc_->setSamplesInternal(before_);
  doc_->setReportInternal(report_);
}

namespace {
// Thresholds only recolour a result; everything else changes what a solve computes.
bool sameSolve(const SolverSettings& a, const SolverSettings& b) {
  return a.setup == b.setup && a.motions == b.motions && a.methods == b.methods &&
         a.invariantAngleToleranceDeg == b.invariantAngleToleranceDeg &&
         a.invariantPitchToleranceMm == b.invariantPitchToleranceMm;
}
}  // namespace

SetSettingsCommand::SetSettingsCommand(WorkbenchDocument* doc, SolverSettings after, const QString& text)
    : doc_(doc), before_(doc->settings()), after_(std::move(after)), report_(doc->report()),
      clearsResult_(!sameSolve(before_, after_)) {
  setText(text);
}

void SetSettingsCommand::redo() {
  doc_->setSettingsInternal(after_);
  if (clearsResult_) doc_->setReportInternal(std::nullopt);
}

void SetSettingsCommand::undo() {
  doc_->setSettingsInternal(before_);
  if (clearsResult_) doc_->setReportInternal(report_);
}

bool SetSettingsCommand::mergeWith(const QUndoCommand* other) {
  const auto* o = dynamic_cast<const SetSettingsCommand*>(other);
  if (o == nullptr || o->text() != text() || o->clearsResult_ || clearsResult_) return false;
  after_ = o->after_;
  return true;
}

SetResultCommand::SetResultCommand(WorkbenchDocument* doc, handeye::HandEyeReport report)
    : doc_(doc), before_(doc->report()), after_(std::move(report)) {
  setText(QObject::tr("Solve"));
}

void SetResultCommand::redo() { doc_->setReportInternal(after_); }
void SetResultCommand::undo() { doc_->setReportInternal(before_); }

}  // namespace hew::gui
