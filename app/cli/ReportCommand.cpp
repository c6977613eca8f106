// `handeye-workbench report SESSION [--report DIR]` (also `--headless SESSION`): the CI
// check after a re-calibration. Runs the calibration job of core/jobs on the session as
// `calibrate` does (the same verdict, flagged samples and exit codes), without writing the
// session; with --report writes result.json, report.html and, in a build with the GUI, the
// figures. Exit 0 all used samples within the thresholds, 1 a threshold exceeded,
// inconsistent samples or degenerate data, 2 bad input.
#include "cli/Command.h"
#include "cli/ReportFigures.h"
#include "jobs/Calibration.h"
#include "jobs/Report.h"
#include "session/SessionImport.h"

#include <filesystem>
#include <iostream>
#include <optional>

namespace hew::cli {

namespace {

struct ReportArgs {
  std::string session, reportDir;
  std::optional<double> maxRotationDeg, maxTranslationMm;
  std::string figureSize = "1280x800";
};

FigureRenderer& rendererSlot() {
  static FigureRenderer r;
  return r;
}

bool parseSize(const std::string& s, int* w, int* h) {
  const auto x = s.find('x');
  if (x == std::string::npos) return false;
  try {
    size_t a = 0, b = 0;
    *w = std::stoi(s.substr(0, x), &a);
    *h = std::stoi(s.substr(x + 1), &b);
    return a == x && b == s.size() - x - 1 && *w >= 64 && *h >= 64 && *w <= 8192 && *h <= 8192;
  } catch (const std::exception&) {
    return false;
  }
}

int runReport(const ReportArgs& a) {
  int width = 0, height = 0;
  if (!parseSize(a.figureSize, &width, &height)) {
    std::cerr << "error: --figure-size needs WxH between 64 and 8192, got '" << a.figureSize
              << "'\n";
    return 2;
  }
  auto opened = session::openSession(a.session);
  if (!opened) {
    std::cerr << "error: " << opened.status().message() << "\n";
    return 2;
  }
  session::Session s = std::move(opened->session);
  const std::string file = opened->file;
  jobs::CalibrationOptions o;
  session::CalibrationSettings settings = s.settings;
  if (a.maxRotationDeg) settings.maxRotationResidualDeg = *a.maxRotationDeg;
  if (a.maxTranslationMm) settings.maxTranslationResidualMm = *a.maxTranslationMm;
  o.settings = settings;
  std::string why;
  if (!o.check(&why)) {
    std::cerr << "error: " << why << "\n";
    return 2;
  }
  NullProgress progress;
  auto outcome = jobs::runCalibration(s, file, o, progress, StopToken());
  if (!outcome) {
    std::cerr << "error: " << outcome.status().message() << "\n";
    return 2;
  }
  s.settings = settings;
  const session::CalibrationResult& r = outcome->result;
  for (const auto& m : outcome->pipeline.messages) std::cerr << "warning: " << m << "\n";
  std::cout << "session: " << file << " (" << jobs::reportText(s, r, outcome->usedSamples);
  const int code = r.assessment.verdict.exitCode;
  (code == 0 ? std::cout : std::cerr)
      << (code == 0 ? "PASS: " : "FAIL: ") << r.assessment.verdict.text << "\n";
  if (a.reportDir.empty()) return code;
  jobs::ReportContent content;
  content.sessionLabel = file;
  std::error_code ec;
  std::filesystem::create_directories(a.reportDir, ec);
  if (const auto& render = figureRenderer(); render && r.report) {
    FigureRequest req;
    req.session = &s;
    req.sessionDir = std::filesystem::absolute(file).parent_path().string();
    req.result = &r;
    req.dir = a.reportDir;
    req.width = width;
    req.height = height;
    FigureOutcome f = render(req);
    for (const auto& w : f.warnings) std::cerr << "warning: " << w << "\n";
    content.figures = std::move(f.written);
    content.glRenderer = std::move(f.glRenderer);
  }
  if (Status st = jobs::writeReport(a.reportDir, s, r, content); !st) {
    std::cerr << "error: " << st.message() << "\n";
    return 2;
  }
  std::cout
      << "report: "
      << std::filesystem::absolute(std::filesystem::path(a.reportDir) / "report.html").string()
      << "\n";
  return code;
}

}  // namespace

void setFigureRenderer(FigureRenderer renderer) { rendererSlot() = std::move(renderer); }
const FigureRenderer& figureRenderer() { return rendererSlot(); }

void registerReportCommand(CLI::App& app, CommandContext& context) {
  auto a = std::make_shared<ReportArgs>();
  CLI::App* cmd = app.add_subcommand("report",
                                     "Calibrate a session as `calibrate` does, print the verdict, "
                                     "write a report (the CI check; also --headless)");
  cmd->add_option("session", a->session,
                  "session file, a folder holding session.json, or a folder of robot_poses.csv + "
                  "camera_poses.csv")
      ->required();
  cmd->add_option("--report", a->reportDir,
                  "write result.json, report.html and the figures into this folder");
  cmd->add_option("--max-rotation-residual-deg", a->maxRotationDeg,
                  "flag samples beyond (default: the session's, 0.5)")
      ->check(positiveNumber("degrees"));
  cmd->add_option("--max-translation-residual-mm", a->maxTranslationMm,
                  "flag samples beyond (default: the session's, 2)")
      ->check(positiveNumber("mm"));
  cmd->add_option("--figure-size", a->figureSize, "figure size WxH in pixels")
      ->capture_default_str();
  cmd->callback([a, &context] { context.exitCode = runReport(*a); });
}

}  // namespace hew::cli
