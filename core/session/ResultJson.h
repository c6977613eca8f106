#pragma once
// The JSON structure every solving command writes and session.json keeps (README "Result
// JSON"): every field carries its unit in its name, every transform is named by its frames.
// Written and read back here, so a saved result reloads as the typed CalibrationResult.

#include "handeye/HandEye.h"
#include "handeye/RobotWorld.h"
#include "session/CalibrationResult.h"
#include "session/Session.h"

#include <nlohmann/json.hpp>

namespace hew::session {

nlohmann::json rigidToJson(const geometry::Rigid3& t);  // 16 numbers, row-major
// Human-readable forms of one transform: translation_m, quaternion_xyzw, axis_angle,
// rpy_deg (REP-103 roll about x, pitch about y, yaw about z).
nlohmann::json rigidDetailsToJson(const geometry::Rigid3& t);

// {"setup", "motion_set", "results": [...], "selected_method", "diagnostics": {...}}
nlohmann::json handEyeReportToJson(const handeye::HandEyeReport& report,
                                   const handeye::HandEyeOptions& options);

// The same structure for AX = ZB (`residuals_axzb` beside the spread `residuals`).
nlohmann::json robotWorldReportToJson(const handeye::RobotWorldReport& report,
                                      const handeye::RobotWorldOptions& options);
std::string robotWorldReportToText(const handeye::RobotWorldReport& report);

// A short table for the terminal.
std::string handEyeReportToText(const handeye::HandEyeReport& report);

// Writes JSON atomically; false with a message on failure.
bool writeJsonFile(const std::string& path, const nlohmann::json& j, std::string* why);

// Reads back what handEyeReportToJson wrote (thresholds into `options` when given).
Expected<handeye::HandEyeReport> handEyeReportFromJson(const nlohmann::json& j,
                                                       handeye::HandEyeOptions* options);

nlohmann::json refinementToJson(const RefinementResult& r, handeye::Setup setup);
Expected<RefinementResult> refinementFromJson(const nlohmann::json& j, handeye::Setup setup);

// The whole result of a calibration of `s` (the `calibrate --json` structure): the report,
// the camera and target, one entry per sample (state, verdict, residuals, pose quality), the
// refinement and the verdict.
nlohmann::json calibrationResultToJson(const CalibrationResult& r, const Session& s);
// Reads it back; `setup` is the session's.
Expected<CalibrationResult> calibrationResultFromJson(const nlohmann::json& j,
                                                      handeye::Setup setup);

}  // namespace hew::session
