#pragma once
// The GUI's entries in the one CLI table (app/cli/Commands.cpp holds the Qt-free ones):
//   handeye-workbench gui [SESSION]   the workbench window (the sample session by default)
// and the figure renderer of `report`. app/main.cpp registers them in a GUI build and maps
// the short forms onto the table: no arguments → gui (or, without a display, report of the
// sample session into ./handeye-report), `--gui [S]` and `SESSION` → gui, `--headless S …` →
// report S ….

#include "cli/Command.h"

#include <string>
#include <vector>

// Registers the workbench's Qt resources (the icon); idempotent.
void hewInitWorkbenchResources();

namespace hew::gui {

void registerGuiCommand(CLI::App& app, cli::CommandContext& context);

// The arguments the CLI table parses for `argv` (the short forms above rewritten).
std::vector<std::string> guiArguments(int argc, char** argv);

}  // namespace hew::gui
