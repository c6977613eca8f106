#pragma once
// Importers: each builds a Session whose image paths are relative to `sessionPath`'s folder.
//   ViSP data folder   <prefix>pose_rPe_<N>.yaml (6-vector t, θu of base_from_gripper),
//                      <prefix>image-<N>.png|jpg, and a ViSP camera XML (optional)
//   CSV pose files     the `solve` command's id,tx,ty,tz,qx,qy,qz,qw files: robot poses
//                      (base_from_gripper, required), camera poses (camera_from_target,
//                      optional), images <images-dir>/<id>.<ext> (optional)
//   MoveIt Calibration pose samples (JSON or YAML): a list of {"effector_wrt_world": 16,
//                      "object_wrt_sensor": 16} (row-major 4×4, base_from_gripper and
//                      camera_from_target)

#include "base/Status.h"
#include "session/Session.h"

#include <string>

namespace hew::session {

Expected<Session> importVispFolder(const std::string& dir, const std::string& sessionPath,
                                   handeye::Setup setup, const targets::TargetSpec& target);

struct CsvImport {
  std::string robotPoses;   // required
  std::string cameraPoses;  // optional
  std::string imagesDir;    // optional: images named <id>.png / .jpg / .jpeg / .bmp
  handeye::Setup setup = handeye::Setup::EyeInHand;
  std::optional<targets::TargetSpec> target;
};
Expected<Session> importCsv(const CsvImport& in, const std::string& sessionPath);

Expected<Session> importMoveItSamples(const std::string& path, handeye::Setup setup);

// What a user may hand any front end as "a session": a session file (.json), a folder holding
// session.json, or a folder holding the solve command's robot_poses.csv and camera_poses.csv
// (imported into a new session whose file would be <folder>/session.json, not written).
struct OpenedSession {
  Session session;
  std::string file;   // the session file (to be created when imported)
  std::string title;  // the folder's name
  bool imported = false;
};
Expected<OpenedSession> openSession(const std::string& path);

// Path of `file` relative to the folder of `sessionPath` (generic form, '/' separators).
std::string relativeToSession(const std::string& file, const std::string& sessionPath);
// Absolute path of a sample's image.
std::string resolveImage(const std::string& image, const std::string& sessionPath);
// The path a sample's image may be opened from: it must lie inside the session's folder once
// `..` and symlinks are resolved (review 2.1: a session could make the program open
// /etc/shadow or any file), unless `allowOutside` (the CLI's --allow-outside-images, or the
// note below). A missing file is returned as it is (its detection says "not found").
// FIFOs, devices and folders are refused when opened, wherever they are (targets/ImageFile.h).
Expected<std::string> containedImage(const std::string& sampleId, const std::string& image,
                                     const std::string& sessionPath, bool allowOutside);
// The importers (ViSP folder, CSV with --images) set notes.allow_outside_images when the
// images they were given lie outside the session's folder (`import visp DIR -o elsewhere`:
// the user chose those images); detection then opens them. Any other session needs the
// caller's permission (PipelineOptions::allowOutsideImages).
inline constexpr const char* kAllowOutsideImagesNote = "allow_outside_images";
bool imagesOutsideAllowed(const Session& s);

}  // namespace hew::session
