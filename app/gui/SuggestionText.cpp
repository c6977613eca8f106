#include "gui/SuggestionText.h"

#include "session/RobotPoseTarget.h"

#include <QCoreApplication>

namespace hew::gui {

namespace {
QString tr(const char* text) { return QCoreApplication::translate("SuggestionText", text); }
}  // namespace

QString suggestionText(const jobs::Proposal& p, const SuggestionContext& c) {
  const acquisition::PoseSuggestion& next = p.next();
  const QString instruction = QString::fromStdString(next.message);
  if (!next.found || !next.baseFromGripper) return instruction;
  QStringList lines;
  if (!c.distanceToGo.isEmpty()) lines << c.distanceToGo;
  lines << tr("Target: %1")
               .arg(QString::fromStdString(
                   session::describeRobotPose(*next.baseFromGripper, c.convention.toStdString())));
  if (c.baseFromGripperNow)
    lines << QString::fromStdString(
        session::describeToolMove(*c.baseFromGripperNow, *next.baseFromGripper));
  if (next.predictedRotationSigmaDeg > 0 && c.rotationSigmaNowDeg > 0)
    lines << tr("Predicted 1σ of X's rotation after this pose: %1° → %2°")
                 .arg(c.rotationSigmaNowDeg, 0, 'f', 4)
                 .arg(next.predictedRotationSigmaDeg, 0, 'f', 4);
  else
    lines << tr(
        "Predicted 1σ after this pose: not known yet (a nonlinear solve gives the "
        "covariance it is predicted from)");
  lines << instruction;
  return lines.join('\n');
}

}  // namespace hew::gui
