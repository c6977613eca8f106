#include "gui/DocumentCommands.h"

#include "session/Assessment.h"
#include "session/SessionPipeline.h"

namespace hew::gui {

SetExcludedCommand::SetExcludedCommand(SessionDocument* doc, std::vector<size_t> indices,
                                       bool exclude, std::string reason)
    : doc_(doc), indices_(std::move(indices)), exclude_(exclude), reason_(std::move(reason)) {
  const auto& samples = doc->samples();
  for (size_t i : indices_) {
    before_.push_back(i < samples.size() ? samples[i].state : session::SampleState::Pending);
    reasons_.push_back(i < samples.size() ? samples[i].reason : std::string());
  }
  result_ = doc->result();
  const QString what = indices_.size() == 1 && indices_[0] < samples.size()
                           ? QString::fromStdString(samples[indices_[0]].id)
                           : QString("%1 samples").arg(indices_.size());
  setText((exclude ? QObject::tr("Exclude %1") : QObject::tr("Include %1")).arg(what));
}

void SetExcludedCommand::redo() {
  for (size_t k = 0; k < indices_.size(); ++k) {
    const size_t i = indices_[k];
    if (i >= doc_->samples().size()) continue;
    if (exclude_) {
      doc_->setSampleStateInternal(i, session::SampleState::Excluded,
                                   reason_.empty() ? "excluded in the workbench" : reason_);
    } else if (before_[k] == session::SampleState::Excluded) {
      // Back to what the pipeline had made of it: usable with a pose, else to detect again.
      const bool hasPose = doc_->samples()[i].pose.has_value();
      doc_->setSampleStateInternal(
          i, hasPose ? session::SampleState::Detected : session::SampleState::Pending, "");
    }
  }
  doc_->setResultInternal(std::nullopt);
}

void SetExcludedCommand::undo() {
  for (size_t k = 0; k < indices_.size(); ++k)
    doc_->setSampleStateInternal(indices_[k], before_[k], reasons_[k]);
  doc_->setResultInternal(result_);
}

SetSamplesCommand::SetSamplesCommand(SessionDocument* doc, std::vector<session::Sample> after,
                                     const QString& text)
    : doc_(doc), before_(doc->samples()), after_(std::move(after)), result_(doc->result()) {
  setText(text);
}

void SetSamplesCommand::redo() {
  doc_->setSamplesInternal(after_);
  doc_->setResultInternal(std::nullopt);
}

void SetSamplesCommand::undo() {
  doc_->setSamplesInternal(before_);
  doc_->setResultInternal(result_);
}

namespace {
// Thresholds only recolour a result; everything else changes what a solve computes.
bool sameSolve(const SolverSettings& a, const SolverSettings& b) {
  const auto& x = a.calibration;
  const auto& y = b.calibration;
  return a.setup == b.setup && x.motions == y.motions && x.methods == y.methods &&
         x.invariantAngleToleranceDeg == y.invariantAngleToleranceDeg &&
         x.invariantPitchToleranceMm == y.invariantPitchToleranceMm && x.refine == y.refine &&
         x.refineIntrinsics == y.refineIntrinsics && x.rejectOutliers == y.rejectOutliers;
}

// The same result judged with other thresholds (the assessment and verdict are re-decided
// by core, so the table, the colours and the verdict follow the new thresholds).
std::optional<session::CalibrationResult> reassessed(const SessionDocument& doc,
                                                     std::optional<session::CalibrationResult> r,
                                                     const SolverSettings& s) {
  if (!r) return r;
  session::Session probe = doc.session();
  probe.settings = s.calibration;
  r->assessment = session::assessSamples(probe, &*r, s.calibration);
  session::decideVerdict(*r, session::poseSamples(probe).size() - r->outliers.size());
  return r;
}
}  // namespace

SetSettingsCommand::SetSettingsCommand(SessionDocument* doc, SolverSettings after,
                                       const QString& text)
    : doc_(doc),
      before_(doc->settings()),
      after_(std::move(after)),
      result_(doc->result()),
      clearsResult_(!sameSolve(before_, after_)) {
  setText(text);
}

void SetSettingsCommand::redo() {
  doc_->setSettingsInternal(after_);
  doc_->setResultInternal(clearsResult_ ? std::nullopt : reassessed(*doc_, result_, after_));
}

void SetSettingsCommand::undo() {
  doc_->setSettingsInternal(before_);
  doc_->setResultInternal(result_);
}

bool SetSettingsCommand::mergeWith(const QUndoCommand* other) {
  const auto* o = dynamic_cast<const SetSettingsCommand*>(other);
  if (o == nullptr || o->text() != text() || o->clearsResult_ || clearsResult_) return false;
  after_ = o->after_;
  return true;
}

SetResultCommand::SetResultCommand(SessionDocument* doc, session::CalibrationResult result)
    : doc_(doc), before_(doc->result()), after_(std::move(result)) {
  setText(QObject::tr("Solve"));
}

void SetResultCommand::redo() { doc_->setResultInternal(after_); }
void SetResultCommand::undo() { doc_->setResultInternal(before_); }

SetIntrinsicsCommand::SetIntrinsicsCommand(SessionDocument* doc, session::CameraInfo camera,
                                           std::vector<session::Sample> after, const QString& text)
    : doc_(doc),
      before_(doc->session().camera),
      after_(std::move(camera)),
      samplesBefore_(doc->samples()),
      samplesAfter_(std::move(after)),
      result_(doc->result()) {
  setText(text);
}

void SetIntrinsicsCommand::redo() {
  doc_->setCameraInternal(after_);
  doc_->setSamplesInternal(samplesAfter_);
  doc_->setResultInternal(std::nullopt);
}

void SetIntrinsicsCommand::undo() {
  doc_->setCameraInternal(before_);
  doc_->setSamplesInternal(samplesBefore_);
  doc_->setResultInternal(result_);
}

RecoverSessionCommand::RecoverSessionCommand(SessionDocument* doc, session::Session recovered)
    : doc_(doc), before_(doc->session()), after_(std::move(recovered)) {
  setText(QObject::tr("Recover autosave"));
}

void RecoverSessionCommand::redo() { doc_->setSessionInternal(after_); }
void RecoverSessionCommand::undo() { doc_->setSessionInternal(before_); }

Status pushIntrinsics(SessionDocument& doc, session::CameraInfo camera, const QString& text) {
  session::Session probe = doc.session();
  session::PipelineReport report;
  if (Status st = session::applyIntrinsics(probe, camera, session::PipelineOptions{}, report); !st)
    return st;
  doc.undoStack()->push(
      new SetIntrinsicsCommand(&doc, std::move(camera), std::move(probe.samples), text));
  return Status::ok();
}

}  // namespace hew::gui
