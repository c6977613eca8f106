#pragma once
// The JSON structure every solving command writes (README "Result JSON"): every field
// carries its unit in its name, every transform is named by its frames.

#include "handeye/HandEye.h"
#include "handeye/RobotWorld.h"

#include <nlohmann/json.hpp>

namespace hew::cli {

nlohmann::json rigidToJson(const geometry::Rigid3& t);  // 16 numbers, row-major
// Human-readable forms of one transform: translation_m, quaternion_xyzw, axis_angle,
// rpy_deg (REP-103 roll about x, pitch about y, yaw about z).
nlohmann::json rigidDetailsToJson(const geometry::Rigid3& t);

// {"setup", "motion_set", "results": [...], "selected_method", "diagnostics": {...}}
nlohmann::json handEyeReportToJson(const handeye::HandEyeReport& report, const handeye::HandEyeOptions& options);

// The same structure for AX = ZB (`residuals_axzb` beside the spread `residuals`).
nlohmann::json robotWorldReportToJson(const handeye::RobotWorldReport& report, const handeye::RobotWorldOptions& options);
std::string robotWorldReportToText(const handeye::RobotWorldReport& report);

// A short table for the terminal.
std::string handEyeReportToText(const handeye::HandEyeReport& report);

// Writes JSON atomically; false with a message on failure.
bool writeJsonFile(const std::string& path, const nlohmann::json& j, std::string* why);

// The --json OUT of every command: nothing when `path` is empty; otherwise writes atomically
// and prints "wrote PATH", or prints the error on stderr and returns false (exit code 2).
bool writeJsonOutput(const std::string& path, const nlohmann::json& j);

}  // namespace hew::cli
