// handeye-workbench: one CLI table for every front end. The Qt-free subcommands are
// registered from app/cli/; a build with the GUI adds `gui`, the figures of `report`, and the
// short forms (no arguments, `--gui`, `SESSION`, `--headless`), see app/gui/GuiMain.h.
#include "cli/Command.h"

#include <exception>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#ifdef HEW_HAVE_GUI
#include "cli/ReportFigures.h"
#include "gui/GuiMain.h"
#include "gui/ReportFigures.h"
#include "widgets/OffscreenContext.h"
#endif

namespace {

// `--version`: the version and the OpenGL renderer the views and the report's figures use
// (README "Rendering"), so that a user can tell llvmpipe from a hardware driver, or learn
// why there is none. Exits 0 either way.
std::string versionText() {
  std::string text = std::string("handeye-workbench ") + HEW_VERSION + "\nGL renderer: ";
#ifdef HEW_HAVE_GUI
  text += hew::widgets::probeSoftwareRenderer();
#else
  text += "none (built without the GUI: no views, no figures)";
#endif
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"HandEye Workbench: hand-eye and robot-world calibration", "handeye-workbench"};
  app.require_subcommand(1);
  app.set_version_flag("--version", versionText);
  hew::cli::CommandContext context;
  for (const auto registrar : hew::cli::commandRegistrars()) registrar(app, context);
#ifdef HEW_HAVE_GUI
  hew::gui::registerGuiCommand(app, context);
  hew::cli::setFigureRenderer(&hew::gui::writeReportFigures);
  std::vector<std::string> args = hew::gui::guiArguments(argc, argv);
#else
  std::vector<std::string> args(argv + 1, argv + argc);
#endif
  try {
    // CLI11 takes the arguments in reverse order.
    std::vector<std::string> reversed(args.rbegin(), args.rend());
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "error: out of memory: the input is too large for this machine (split it, or use "
                 "fewer samples or --motions consecutive)\n";
    return 2;
  } catch (const std::exception& e) {
    // Core returns Status values; this catches library exceptions (OpenCV, yaml-cpp, json)
    // that a command failed to translate, so that the user still gets a message.
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (...) {
    std::cerr << "error: an unexpected failure (not a standard exception): please report it\n";
    return 2;
  }
  return context.exitCode;
}
