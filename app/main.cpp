// handeye-workbench: the headless command-line front end (and, when built with the GUI,
// the workbench window). Every subcommand is registered from app/cli/.
#include "cli/Command.h"

#include <cstdio>
#include <exception>
#include <iostream>

#ifdef HEW_HAVE_GUI
namespace hew::gui {
// Returns -1 when argv does not ask for the GUI or headless report (then the CLI runs).
int runGuiOrHeadless(int argc, char** argv);
}  // namespace hew::gui
#endif

int main(int argc, char** argv) {
#ifdef HEW_HAVE_GUI
  if (const int code = hew::gui::runGuiOrHeadless(argc, argv); code >= 0) return code;
#endif
  CLI::App app{"HandEye Workbench: hand-eye and robot-world calibration", "handeye-workbench"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("handeye-workbench 0.1.0"));
  hew::cli::CommandContext context;
  for (const auto registrar : hew::cli::commandRegistrars()) registrar(app, context);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const std::exception& e) {
    // Core returns Status values; this catches library exceptions (OpenCV, yaml-cpp, json)
    // that a command failed to translate, so that the user still gets a message.
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  return context.exitCode;
}
