#include "gui/ResultPanel.h"

#include "geometry/Rotation.h"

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
  export_ = new QPushButton(tr("Export result JSON…"));
  buttons->addWidget(copy_);
  buttons->addWidget(export_);
  buttons->addStretch(1);
  layout->addLayout(buttons);
  connect(copy_, &QPushButton::clicked, this, [this] { QApplication::clipboard()->setText(plainText()); });
  connect(export_, &QPushButton::clicked, this, &ResultPanel::exportRequested);
}

QString ResultPanel::plainText() const { return text_->toPlainText(); }

void ResultPanel::setMessage(const QString& html) { text_->setHtml(html); }

QString ResultPanel::transformHtml(const QString& name, const geometry::Rigid3& t, const handeye::Uncertainty* sigma) {
  const Eigen::Matrix4d m = t.matrix();
  QString h = QString("<h3>%1</h3><pre>").arg(name);
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) h += QString("%1 ").arg(m(r, c), 11, 'f', c == 3 && r < 3 ? 6 : 7);
    h += "\n";
  }
  h += "</pre>";
  const Eigen::Vector3d tr = t.translation() * 1000.0;
  const Eigen::Vector4d q = t.quaternionXyzw();
  const auto aa = geometry::axisAngleFromRotation(t.rotation());
  const auto rpy = geometry::rollPitchYawFromRotation(t.rotation());
  constexpr double deg = 180.0 / M_PI;
  const QString sr = sigma && sigma->available ? QString(" ± %1°").arg(sigma->rotationDeg, 0, 'f', 4) : QString();
  const QString st = sigma && sigma->available ? QString(" ± %1 mm").arg(sigma->translationM * 1000, 0, 'f', 3) : QString();
  h += "<table cellspacing=4>";
  h += QString("<tr><td>translation</td><td><tt>%1, %2, %3 mm%4</tt></td></tr>")
           .arg(tr.x(), 0, 'f', 3).arg(tr.y(), 0, 'f', 3).arg(tr.z(), 0, 'f', 3).arg(st);
  h += QString("<tr><td>quaternion x y z w</td><td><tt>%1, %2, %3, %4</tt></td></tr>")
           .arg(q(0), 0, 'f', 7).arg(q(1), 0, 'f', 7).arg(q(2), 0, 'f', 7).arg(q(3), 0, 'f', 7);
  h += QString("<tr><td>axis-angle</td><td><tt>(%1, %2, %3) %4°%5</tt></td></tr>")
           .arg(aa.axis.x(), 0, 'f', 5).arg(aa.axis.y(), 0, 'f', 5).arg(aa.axis.z(), 0, 'f', 5)
           .arg(aa.angle * deg, 0, 'f', 4).arg(sr);
  h += QString("<tr><td>roll pitch yaw (REP-103)</td><td><tt>%1°, %2°, %3°%4</tt></td></tr>")
           .arg(rpy.roll * deg, 0, 'f', 4).arg(rpy.pitch * deg, 0, 'f', 4).arg(rpy.yaw * deg, 0, 'f', 4).arg(sr);
  h += "</table>";
  return h;
}

void ResultPanel::setFrom(const WorkbenchDocument& doc) {
  const auto& report = doc.report();
  if (!report) {
    text_->setHtml(doc.samples().empty() ? tr("<p>No session.</p>")
                                         : tr("<p>Not solved yet. Press <b>Solve</b> (F5).</p>"));
    return;
  }
  const int shown = doc.displayedMethod() >= 0 ? doc.displayedMethod() : report->selected;
  if (shown < 0 || shown >= static_cast<int>(report->results.size()) || !report->results[static_cast<size_t>(shown)].ok) {
    text_->setHtml(tr("<p>No method produced a result.</p>"));
    return;
  }
  const auto& r = report->results[static_cast<size_t>(shown)];
  QString h = QString("<p><b>%1</b>%2 — rotation residual RMS %3°, translation residual RMS %4 mm</p>")
                  .arg(handeye::methodName(r.method))
                  .arg(shown == report->selected ? tr(" (recommended)") : QString())
                  .arg(r.spread.rotationDegRms, 0, 'f', 4)
                  .arg(r.spread.translationMRms * 1000, 0, 'f', 3);
  if (report->setup == handeye::Setup::EyeInHand) {
    h += transformHtml("gripper_from_camera", r.gripperFromCamera, &r.uncertainty);
    h += transformHtml("base_from_target", r.baseFromTarget, nullptr);
  } else {
    h += transformHtml("base_from_camera", r.baseFromCamera, &r.uncertainty);
    h += transformHtml("gripper_from_target", r.gripperFromTarget, nullptr);
  }
  if (!r.uncertainty.available && !r.uncertainty.note.empty())
    h += QString("<p><i>1σ: %1</i></p>").arg(QString::fromStdString(r.uncertainty.note).toHtmlEscaped());
  for (const auto& w : report->diagnostics.warnings)
    h += QString("<p style='color:#b06000'>⚠ %1</p>").arg(QString::fromStdString(w).toHtmlEscaped());
  text_->setHtml(h);
}

}  // namespace hew::gui
