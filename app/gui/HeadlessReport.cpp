#include "gui/HeadlessReport.h"

#include "cli/HandEyeJson.h"
#include "gui/ResultPanel.h"
#include "gui/SolveJob.h"
#include "gui/WorkbenchDocument.h"
#include "widgets/OffscreenRenderer.h"
#include "widgets/Palette.h"

#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QSaveFile>

#include <cmath>
#include <ostream>

namespace hew::gui {

const char* headlessUsage() {
  return "usage: handeye-workbench --headless SESSION [--report DIR] [--max-rotation-residual-deg X]\n"
         "                          [--max-translation-residual-mm Y] [--figure-size WxH]\n"
         "  SESSION  a workbench document (.hew.json) or a folder with robot_poses.csv and camera_poses.csv\n"
         "  exit 0 all samples within the thresholds, 1 a threshold exceeded or degenerate data, 2 bad input\n";
}

bool parseHeadlessArguments(int argc, char** argv, HeadlessOptions* o, QString* error) {
  for (int i = 0; i < argc; ++i) {
    const QString a = QString::fromLocal8Bit(argv[i]);
    auto next = [&](QString* value) {
      if (i + 1 >= argc) {
        *error = a + " needs a value";
        return false;
      }
      *value = QString::fromLocal8Bit(argv[++i]);
      return true;
    };
    auto number = [&](double* v) {
      QString s;
      if (!next(&s)) return false;
      bool ok = false;
      *v = s.toDouble(&ok);
      if (!ok || !std::isfinite(*v) || *v <= 0) {
        *error = a + " needs a positive number, got '" + s + "'";
        return false;
      }
      return true;
    };
    if (a == "--report") {
      if (!next(&o->reportDir)) return false;
    } else if (a == "--max-rotation-residual-deg") {
      if (!number(&o->maxRotationResidualDeg)) return false;
    } else if (a == "--max-translation-residual-mm") {
      if (!number(&o->maxTranslationResidualMm)) return false;
    } else if (a == "--figure-size") {
      QString s;
      if (!next(&s)) return false;
      const auto parts = s.split('x');
      bool okW = false, okH = false;
      if (parts.size() == 2) {
        o->figureWidth = parts[0].toInt(&okW);
        o->figureHeight = parts[1].toInt(&okH);
      }
      if (!okW || !okH || o->figureWidth < 64 || o->figureHeight < 64 || o->figureWidth > 8192 || o->figureHeight > 8192) {
        *error = "--figure-size needs WxH between 64 and 8192, got '" + s + "'";
        return false;
      }
    } else if (a.startsWith("--")) {
      *error = "unknown option " + a;
      return false;
    } else if (o->session.isEmpty()) {
      o->session = a;
    } else {
      *error = "more than one session given: " + o->session + " and " + a;
      return false;
    }
  }
  if (o->session.isEmpty()) {
    *error = "no session given";
    return false;
  }
  return true;
}

namespace {

QString esc(const std::string& s) { return QString::fromStdString(s).toHtmlEscaped(); }

QString stateCss(widgets::SampleState s) {
  const auto c = widgets::stateColor(s);
  return QColor::fromRgbF(c.r, c.g, c.b).name();
}

bool writeText(const QString& path, const QByteArray& data, std::ostream& err) {
  QSaveFile f(path);
  if (!f.open(QIODevice::WriteOnly) || f.write(data) != data.size() || !f.commit()) {
    err << "error: cannot write " << path.toStdString() << ": " << f.errorString().toStdString() << "\n";
    return false;
  }
  return true;
}

}  // namespace

int runHeadless(const HeadlessOptions& o, std::ostream& out, std::ostream& err) {
  widgets::quietVtkOutput();
  WorkbenchDocument doc;
  if (Status st = doc.load(o.session); !st) {
    err << "error: " << st.message() << "\n";
    return 2;
  }
  SolverSettings settings = doc.settings();
  if (o.maxRotationResidualDeg > 0) settings.maxRotationResidualDeg = o.maxRotationResidualDeg;
  if (o.maxTranslationResidualMm > 0) settings.maxTranslationResidualMm = o.maxTranslationResidualMm;
  doc.setSettingsInternal(settings);
  const auto used = widgets::usedSamples(doc.samples());
  const SolveOutcome outcome = solveMethods(used, settings.toOptions(), nullptr, nullptr);
  if (outcome.ok) doc.setReportInternal(outcome.report);
  const widgets::SceneSnapshot snap = doc.snapshot(-1);

  // Verdict: every used sample within both thresholds under the recommended method.
  std::vector<std::string> over;
  for (const auto& s : snap.samples)
    if (s.state == widgets::SampleState::OverThreshold || s.state == widgets::SampleState::Inconsistent)
      over.push_back(s.id + ": " + s.reason);
  int code = 0;
  std::string verdict;
  if (!outcome.ok) {
    code = outcome.degenerate ? 1 : 2;
    verdict = (outcome.degenerate ? "degenerate data: " : "cannot solve: ") + outcome.error.toStdString();
  } else if (outcome.report.selected < 0) {
    code = 1;
    verdict = "no method produced a result";
  } else if (!over.empty()) {
    code = 1;
    verdict = std::to_string(over.size()) + " sample(s) beyond the thresholds or inconsistent";
  } else {
    verdict = "all " + std::to_string(used.size()) + " used samples within the thresholds";
  }

  out << "session: " << o.session.toStdString() << " (" << doc.samples().size() << " samples, " << used.size()
      << " used)\n";
  if (outcome.ok) out << cli::handEyeReportToText(outcome.report);
  for (const auto& s : over) out << "  flagged " << s << "\n";
  (code == 0 ? out : err) << (code == 0 ? "PASS: " : "FAIL: ") << verdict << "\n";

  if (o.reportDir.isEmpty()) return code;
  QDir dir(o.reportDir);
  if (!dir.exists() && !QDir().mkpath(o.reportDir)) {
    err << "error: cannot create the report folder " << o.reportDir.toStdString() << "\n";
    return 2;
  }
  // result.json: the solve command's structure, plus the verdict.
  nlohmann::json j;
  if (outcome.ok) j = cli::handEyeReportToJson(outcome.report, settings.toOptions());
  j["session"] = o.session.toStdString();
  j["passed"] = code == 0;
  j["verdict"] = verdict;
  j["max_rotation_residual_deg"] = settings.maxRotationResidualDeg;
  j["max_translation_residual_mm"] = settings.maxTranslationResidualMm;
  nlohmann::json flagged = nlohmann::json::array();
  for (const auto& s : snap.samples)
    if (s.state != widgets::SampleState::Good)
      flagged.push_back({{"id", s.id}, {"state", widgets::sampleStateName(s.state)}, {"reason", s.reason}});
  j["flagged_samples"] = flagged;
  if (!writeText(dir.filePath("result.json"), QByteArray::fromStdString(j.dump(2)), err)) return 2;

  // Figures through the EGL software renderer.
  QStringList figures;
  std::string why;
  auto renderer = widgets::OffscreenRenderer::create(&why);
  if (!renderer) {
    err << "warning: no figures (software rendering unavailable: " << why << ")\n";
  } else {
    auto save = [&](const Expected<QImage>& image, const QString& name) {
      if (!image) {
        err << "warning: figure " << name.toStdString() << ": " << image.status().message() << "\n";
        return;
      }
      if (!image->save(dir.filePath(name))) {
        err << "warning: cannot write " << dir.filePath(name).toStdString() << "\n";
        return;
      }
      figures << name;
    };
    save(renderer->renderScene(snap, o.figureWidth, o.figureHeight), "scene.png");
    save(renderer->renderPlot(widgets::PlotKind::SampleResiduals, snap, o.figureWidth, o.figureHeight), "residuals.png");
    save(renderer->renderPlot(widgets::PlotKind::InvariantMismatch, snap, o.figureWidth, o.figureHeight), "invariants.png");
    save(renderer->renderPlot(widgets::PlotKind::SolverComparison, snap, o.figureWidth, o.figureHeight / 2), "solvers.png");
    bool hasImages = false;
    for (const auto& s : snap.samples) hasImages |= !s.detectedCorners.empty() && !s.cornersFromPose;
    if (hasImages) save(renderer->renderPlot(widgets::PlotKind::Reprojection, snap, o.figureWidth, o.figureHeight / 2), "reprojection.png");
  }

  // report.html
  QString h;
  h += "<!DOCTYPE html><html><head><meta charset='utf-8'><title>Hand-eye calibration report</title><style>"
       "body{font-family:sans-serif;max-width:1300px;margin:auto;padding:1em;color:#222}"
       "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:3px 8px;text-align:left}"
       ".pass{background:#e3f6e6;border:2px solid #2ea84d;padding:8px}.fail{background:#fde6e6;border:2px solid #d02030;padding:8px}"
       "img{max-width:100%;border:1px solid #ccc}pre{background:#f6f6f6;padding:6px}</style></head><body>";
  h += "<h1>Hand-eye calibration report</h1>";
  h += QString("<p>Session <code>%1</code>, %2 samples (%3 used), setup %4. Generated %5 by handeye-workbench --headless.</p>")
           .arg(o.session.toHtmlEscaped()).arg(doc.samples().size()).arg(used.size())
           .arg(handeye::setupName(settings.setup)).arg(QDateTime::currentDateTimeUtc().toString(Qt::ISODate));
  h += QString("<p class='%1'><b>%2</b> %3 (thresholds: rotation %4°, translation %5 mm per sample)</p>")
           .arg(code == 0 ? "pass" : "fail").arg(code == 0 ? "PASS" : "FAIL").arg(esc(verdict))
           .arg(settings.maxRotationResidualDeg).arg(settings.maxTranslationResidualMm);
  if (outcome.ok && outcome.report.selected >= 0) {
    const auto& r = outcome.report.results[static_cast<size_t>(outcome.report.selected)];
    if (settings.setup == handeye::Setup::EyeInHand) {
      h += ResultPanel::transformHtml("gripper_from_camera (" + QString(handeye::methodName(r.method)) + ")", r.gripperFromCamera, &r.uncertainty);
      h += ResultPanel::transformHtml("base_from_target", r.baseFromTarget, nullptr);
    } else {
      h += ResultPanel::transformHtml("base_from_camera (" + QString(handeye::methodName(r.method)) + ")", r.baseFromCamera, &r.uncertainty);
      h += ResultPanel::transformHtml("gripper_from_target", r.gripperFromTarget, nullptr);
    }
    h += "<h2>Methods</h2><table><tr><th>method</th><th>status</th><th>rotation RMS (°)</th><th>translation RMS (mm)</th>"
         "<th>1σ rotation (°)</th><th>1σ translation (mm)</th><th>time (ms)</th></tr>";
    for (size_t i = 0; i < outcome.report.results.size(); ++i) {
      const auto& m = outcome.report.results[i];
      h += QString("<tr><td>%1%2</td><td>%3</td><td>%4</td><td>%5</td><td>%6</td><td>%7</td><td>%8</td></tr>")
               .arg(handeye::methodName(m.method)).arg(static_cast<int>(i) == outcome.report.selected ? " (recommended)" : "")
               .arg(m.ok ? "ok" : esc(m.error)).arg(m.spread.rotationDegRms, 0, 'f', 4)
               .arg(m.spread.translationMRms * 1000, 0, 'f', 3)
               .arg(m.uncertainty.available ? QString::number(m.uncertainty.rotationDeg, 'f', 4) : "–")
               .arg(m.uncertainty.available ? QString::number(m.uncertainty.translationM * 1000, 'f', 3) : "–")
               .arg(m.timeUs / 1000.0, 0, 'f', 2);
    }
    h += "</table>";
    for (const auto& w : outcome.report.diagnostics.warnings) h += "<p>⚠ " + esc(w) + "</p>";
  }
  for (const auto& f : figures) h += QString("<h2>%1</h2><img src='%1' alt='%1'>").arg(f);
  h += "<h2>Samples</h2><table><tr><th>sample</th><th>state</th><th>rotation (°)</th><th>translation (mm)</th><th>why</th></tr>";
  for (const auto& s : snap.samples)
    h += QString("<tr><td>%1</td><td style='color:%2'><b>%3</b></td><td>%4</td><td>%5</td><td>%6</td></tr>")
             .arg(esc(s.id)).arg(stateCss(s.state)).arg(widgets::sampleStateName(s.state))
             .arg(std::isfinite(s.rotationResidualDeg) ? QString::number(s.rotationResidualDeg, 'f', 3) : "–")
             .arg(std::isfinite(s.translationResidualMm) ? QString::number(s.translationResidualMm, 'f', 2) : "–")
             .arg(esc(s.reason));
  h += "</table></body></html>\n";
  if (!writeText(dir.filePath("report.html"), h.toUtf8(), err)) return 2;
  out << "report: " << QFileInfo(dir.filePath("report.html")).absoluteFilePath().toStdString() << "\n";
  return code;
}

}  // namespace hew::gui
