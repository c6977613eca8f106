#pragma once
// The --json OUT of every command, and the result-JSON helpers of core/session under the
// names the commands use.

#include "session/ResultJson.h"

#include <nlohmann/json.hpp>

#include <string>

namespace hew::cli {

using session::handEyeReportToJson;
using session::handEyeReportToText;
using session::rigidDetailsToJson;
using session::rigidToJson;
using session::robotWorldReportToJson;
using session::robotWorldReportToText;
using session::writeJsonFile;

// Nothing when `path` is empty; otherwise writes atomically and prints "wrote PATH", or
// prints the error on stderr and returns false (exit code 2).
bool writeJsonOutput(const std::string& path, const nlohmann::json& j);

}  // namespace hew::cli
