#pragma once
// For the widget tests: the command line run on the session a GUI solved must give the GUI's
// answer ("one session, one pipeline"). HEW_WORKBENCH_EXE: CMake.
#include "session/CalibrationResult.h"
#include "session/ResultJson.h"

#include <QFile>
#include <QIODevice>
#include <QProcess>
#include <QString>
#include <QStringList>
#include <QTemporaryDir>
#include <QtGlobal>
#include <nlohmann/json.hpp>

namespace hew::testdata {

// `calibrate --dry-run --json` and `report` on the session file `file`: the same exit code,
// selected transforms (1e-12), refinement, flagged samples and verdict as the GUI's `gui`.
inline bool sameAnswerFromTheCommandLine(const QString& file, const QTemporaryDir& dir,
                                         const session::CalibrationResult& gui) {
  auto run = [](const QStringList& args) {
    QProcess p;
    p.start(QStringLiteral(HEW_WORKBENCH_EXE), args);
    if (!p.waitForFinished(120000)) return -1;
    return p.exitCode();
  };
  const int calibrateCode =
      run({"calibrate", file, "--dry-run", "--json", dir.filePath("calibrate.json")});
  const int reportCode = run({"report", file, "--report", dir.filePath("report")});
  bool same = true;
  auto expect = [&same](bool ok, const char* what) {
    if (!ok) qWarning("differs from the GUI: %s", what);
    same = same && ok;
  };
  expect(calibrateCode == gui.assessment.verdict.exitCode, "calibrate's exit code");
  expect(reportCode == gui.assessment.verdict.exitCode, "report's exit code");
  const auto& best = gui.report->results[static_cast<size_t>(gui.report->selected)];
  for (const QString& out : {dir.filePath("calibrate.json"), dir.filePath("report/result.json")}) {
    QFile f(out);
    if (!f.open(QIODevice::ReadOnly)) {
      expect(false, "no result JSON");
      continue;
    }
    const auto j = nlohmann::json::parse(f.readAll().toStdString());
    auto r = session::calibrationResultFromJson(j, gui.report->setup);
    if (!r || !r->report || r->report->selected != gui.report->selected) {
      expect(false, "the selected method");
      continue;
    }
    const auto& other = r->report->results[static_cast<size_t>(r->report->selected)];
    expect((other.handEye.matrix() - best.handEye.matrix()).cwiseAbs().maxCoeff() < 1e-12,
           "the hand-eye transform");
    expect((other.world.matrix() - best.world.matrix()).cwiseAbs().maxCoeff() < 1e-12,
           "the world transform");
    expect(r->refinement.has_value() == gui.refinement.has_value(), "refinement");
    if (r->refinement && gui.refinement)
      expect((r->refinement->handEye.matrix() - gui.refinement->handEye.matrix())
                     .cwiseAbs()
                     .maxCoeff() < 1e-12,
             "the refined hand-eye transform");
    expect(r->assessment.verdict.flagged == gui.assessment.verdict.flagged, "flagged samples");
    expect(r->assessment.verdict.passed == gui.assessment.verdict.passed, "the verdict");
  }
  return same;
}

}  // namespace hew::testdata
