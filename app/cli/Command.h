#pragma once
// The CLI subcommand table. Each command lives in its own file and adds itself to the
// CLI11 app through a registrar listed in Commands.cpp. A command's callback sets
// `exitCode`: 0 success, 1 a result that fails a check (threshold, degenerate data),
// 2 bad input (message on stderr).

#include <CLI/CLI.hpp>

#include <cmath>
#include <string>

namespace hew::cli {

struct CommandContext {
  int exitCode = 0;
};

using Registrar = void (*)(CLI::App& app, CommandContext& context);

// Every registrar, in the order `--help` lists them.
const std::vector<Registrar>& commandRegistrars();

// A CLI11 check for a positive, finite number; the message names the unit ("mm").
inline CLI::Validator positiveNumber(const std::string& unit) {
  return CLI::Validator(
      [unit](std::string& text) -> std::string {
        try {
          size_t used = 0;
          const double v = std::stod(text, &used);
          if (used == text.size() && std::isfinite(v) && v > 0) return {};
        } catch (const std::exception&) {
        }
        return "needs a positive number of " + unit + ", got '" + text + "'";
      },
      "POSITIVE " + unit);
}

// The `study` parent command, created on first use, so that each study registers
// `study <name>` from its own file.
CLI::App* studyCommand(CLI::App& app);

}  // namespace hew::cli
