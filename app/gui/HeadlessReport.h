#pragma once
// `handeye-workbench --headless SESSION [--report DIR] [--max-rotation-residual-deg X]
// [--max-translation-residual-mm Y]`: loads a session, solves with every method, writes
// DIR/result.json, DIR/report.html and PNG figures rendered with the EGL software path
// (no display needed), and returns 0 when every used sample is within the thresholds,
// 1 when one is not or the data is degenerate, 2 on bad input.

#include <QString>

#include <iosfwd>

namespace hew::gui {

struct HeadlessOptions {
  QString session;
  QString reportDir;                    // empty: no files, summary on stdout only
  double maxRotationResidualDeg = -1;   // < 0: the session's threshold
  double maxTranslationResidualMm = -1;
  int figureWidth = 1280, figureHeight = 800;
};

int runHeadless(const HeadlessOptions& options, std::ostream& out, std::ostream& err);

// Parses argv after "--headless"; false with a message on bad arguments.
bool parseHeadlessArguments(int argc, char** argv, HeadlessOptions* options, QString* error);
const char* headlessUsage();

}  // namespace hew::gui
