#pragma once
// The session file. Every file carries "format": "handeye-workbench-session" and
// "schema_version"; older versions are migrated on load (migrateSessionJson), newer ones are
// refused with a message. Saving writes a temporary file and renames it over the old one.

#include "base/Status.h"
#include "session/Session.h"

#include <nlohmann/json.hpp>

#include <string>

namespace hew::session {

nlohmann::json targetToJson(const targets::TargetSpec& t);
Expected<targets::TargetSpec> targetFromJson(const nlohmann::json& j);
nlohmann::json intrinsicsToJson(const camera::CameraIntrinsics& c);
Expected<camera::CameraIntrinsics> intrinsicsFromJson(const nlohmann::json& j);
nlohmann::json rigidToJson16(const geometry::Rigid3& t);
Expected<geometry::Rigid3> rigidFromJson16(const nlohmann::json& j, const std::string& what);

nlohmann::json settingsToJson(const CalibrationSettings& c);
Expected<CalibrationSettings> settingsFromJson(const nlohmann::json& j);

nlohmann::json sessionToJson(const Session& s);
Expected<Session> sessionFromJson(const nlohmann::json& j);
// Brings an older document to kSessionSchemaVersion in place. Schema 0 (pre-release files)
// had no schema_version, "robot_pose": [tx, ty, tz, qx, qy, qz, qw] per sample and "mode"
// instead of "setup". Schema 1 kept the workbench's thresholds under notes.workbench (now
// "settings") and an untyped "result".
Status migrateSessionJson(nlohmann::json& j);

Expected<Session> loadSession(const std::string& path);
Status saveSession(const std::string& path, const Session& s);

}  // namespace hew::session
