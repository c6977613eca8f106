#include "gui/ResultPanel.h"

#include "jobs/Report.h"

#include <QApplication>
#include <QClipboard>
#include <QHBoxLayout>
#include <QPushButton>
#include <QTextBrowser>
#include <QVBoxLayout>

#include <cmath>

namespace hew::gui {

ResultPanel::ResultPanel(QWidget* parent) : QWidget(parent) {
  setObjectName("resultPanel");
  auto* layout = new QVBoxLayout(this);
  text_ = new QTextBrowser;
  text_->setObjectName("resultText");
  text_->setOpenLinks(false);
  layout->addWidget(text_, 1);
  auto* buttons = new QHBoxLayout;
  copy_ = new QPushButton(tr("Copy"));
  copy_->setToolTip(tr("Copy the result as text"));
  export_ = new QPushButton(tr("Export…"));
  export_->setToolTip(
      tr("Write the transform for ROS 2 / ROS 1, URDF, OpenCV or easy_handeye, "
         "or the samples (Ctrl+E)"));
  buttons->addWidget(copy_);
  buttons->addWidget(export_);
  buttons->addStretch(1);
  layout->addLayout(buttons);
  connect(copy_, &QPushButton::clicked, this,
          [this] { QApplication::clipboard()->setText(plainText()); });
  connect(export_, &QPushButton::clicked, this, &ResultPanel::exportRequested);
}

QString ResultPanel::plainText() const { return text_->toPlainText(); }

void ResultPanel::setMessage(const QString& html) { text_->setHtml(html); }

QString ResultPanel::transformHtml(const QString& name, const geometry::Rigid3& t,
                                   const handeye::Uncertainty* sigma) {
  // The report's table (core/jobs/Report), so that the panel and the report read the same.
  return QString::fromStdString(jobs::transformHtml(name.toStdString(), t, sigma));
}

void ResultPanel::setFrom(const SessionDocument& doc) {
  const handeye::HandEyeReport* report = doc.report();
  if (report == nullptr) {
    text_->setHtml(doc.samples().empty() ? tr("<p>No session.</p>")
                                         : tr("<p>Not solved yet. Press <b>Solve</b> (F5).</p>"));
    return;
  }
  const int shown = doc.displayedMethod() >= 0 ? doc.displayedMethod() : report->selected;
  if (shown < 0 || shown >= static_cast<int>(report->results.size()) ||
      !report->results[static_cast<size_t>(shown)].ok) {
    text_->setHtml(tr("<p>No method produced a result.</p>"));
    return;
  }
  const auto& r = report->results[static_cast<size_t>(shown)];
  QString h =
      QString("<p><b>%1</b>%2 — rotation residual RMS %3°, translation residual RMS %4 mm</p>")
          .arg(handeye::methodName(r.method))
          .arg(shown == report->selected ? tr(" (recommended)") : QString())
          .arg(r.spread.rotationDegRms, 0, 'f', 4)
          .arg(r.spread.translationMRms * 1000, 0, 'f', 3);
  const handeye::FrameNames names = handeye::frameNames(report->setup);
  h += transformHtml(names.handEye, r.handEye, &r.uncertainty);
  h += transformHtml(names.world, r.world, nullptr);
  if (!r.uncertainty.available && !r.uncertainty.note.empty())
    h += QString("<p><i>1σ: %1</i></p>")
             .arg(QString::fromStdString(r.uncertainty.note).toHtmlEscaped());
  for (const auto& w : report->diagnostics.warnings)
    h +=
        QString("<p style='color:#b06000'>⚠ %1</p>").arg(QString::fromStdString(w).toHtmlEscaped());
  const session::CalibrationResult& result = *doc.result();
  if (result.refinement)
    h += QString("<p>Image-space refinement over %1 images: reprojection RMS %2 → %3 px.</p>")
             .arg(result.refinement->sampleCount)
             .arg(result.refinement->rmsBeforePx, 0, 'f', 3)
             .arg(result.refinement->rmsAfterPx, 0, 'f', 3) +
         transformHtml(QString(names.handEye) + tr(" (refined in image space)"),
                       result.refinement->handEye, nullptr);
  else if (!result.refinementError.empty())
    h += QString("<p><i>Image-space refinement: %1</i></p>")
             .arg(QString::fromStdString(result.refinementError).toHtmlEscaped());
  const session::Verdict& v = result.assessment.verdict;
  const QString convention =
      result.conventions.message.empty()
          ? QString()
          : QString("<p style='background:#fde6e6;padding:4px'><b>%1</b> %2</p>")
                .arg(tr("Check the input:"),
                     QString::fromStdString(result.conventions.message).toHtmlEscaped());
  h = QString("<p style='background:%1;padding:4px'><b>%2</b> %3</p>")
          .arg(v.passed ? "#e3f6e6" : "#fde6e6", v.passed ? tr("PASS") : tr("FAIL"),
               QString::fromStdString(v.text).toHtmlEscaped()) +
      convention + h;
  text_->setHtml(h);
}

}  // namespace hew::gui
