// `handeye-workbench export SESSION --format FORMAT -o OUT`: the calibrated transform of a
// session (the selected method of its last solve, or --method) or its samples, through the
// core exporter the GUI's Export dialog uses (session/SessionExporter.h).
#include "cli/Command.h"
#include "session/SessionExporter.h"
#include "session/SessionJson.h"

#include <iostream>

namespace hew::cli {

namespace {

struct ExportArgs {
  std::string session, format, output, parent, child, method;
};

int runExport(const ExportArgs& a) {
  const auto format = session::exportFormatFromName(a.format);
  if (!format) {
    std::cerr << "error: --format '" << a.format << "' is unknown: use one of "
              << session::exportFormatNames() << "\n";
    return 2;
  }
  auto s = session::loadSession(a.session);
  if (!s) {
    std::cerr << "error: " << s.status().message() << "\n";
    return 2;
  }
  session::ExportRequest request;
  request.format = *format;
  request.output = a.output;
  request.method = a.method;
  request.parent = a.parent;
  request.child = a.child;
  // Exit 2 for a bad request or a file that cannot be written, 1 for a session that lacks what
  // the format needs (no result, no such method, no detected sample, no intrinsics).
  if (Status st = session::checkExportRequest(*s, request); !st) {
    std::cerr << "error: " << st.message() << "\n";
    return 2;
  }
  auto out = session::exportSession(*s, request);
  if (!out) {
    std::cerr << "error: " << a.session << ": " << out.status().message() << "\n";
    return out.status().code() == StatusCode::IoError ? 2 : 1;
  }
  std::cout << "wrote";
  for (size_t k = 0; k < out->files.size(); ++k)
    std::cout << (k == 0 ? " " : " and ") << out->files[k].path;
  if (!out->transformKey.empty())
    std::cout << " (" << out->transformKey << ", " << out->method << ")";
  std::cout << "\n";
  return 0;
}

}  // namespace

void registerExportCommand(CLI::App& app, CommandContext& context) {
  auto a = std::make_shared<ExportArgs>();
  CLI::App* cmd = app.add_subcommand(
      "export",
      "Export a session: its calibrated transform (JSON, OpenCV YAML, ROS 2 / ROS 1, URDF, "
      "easy_handeye) or its samples (MoveIt, easy_handeye, pose and projection CSV)");
  cmd->add_option("session", a->session, "session file")->required();
  cmd->add_option("--format", a->format, session::exportFormatNames())->required();
  cmd->add_option("-o,--output", a->output, "file to write")->required();
  cmd->add_option(
      "--method", a->method,
      "result to export (default: the selected method; 'refinement' for the image refinement)");
  cmd->add_option("--parent", a->parent,
                  "parent frame (default: the session's frame names, imported from easy_handeye, "
                  "else tool0 for eye-in-hand, base_link for eye-to-hand)");
  cmd->add_option("--child", a->child,
                  "child frame (default: the session's, else camera_optical_frame)");
  cmd->callback([a, &context] { context.exitCode = runExport(*a); });
}

}  // namespace hew::cli
