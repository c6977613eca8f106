#pragma once
// The CLI subcommand table. Each command lives in its own file and adds itself to the
// CLI11 app through a registrar listed in Commands.cpp. A command's callback sets
// `exitCode`: 0 success, 1 a result that fails a check (threshold, degenerate data),
// 2 bad input (message on stderr).

#include <CLI/CLI.hpp>

namespace hew::cli {

struct CommandContext {
  int exitCode = 0;
};

using Registrar = void (*)(CLI::App& app, CommandContext& context);

// Every registrar, in the order `--help` lists them.
const std::vector<Registrar>& commandRegistrars();

// The `study` parent command, created on first use, so that each study registers
// `study <name>` from its own file.
CLI::App* studyCommand(CLI::App& app);

}  // namespace hew::cli
