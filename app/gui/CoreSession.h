#pragma once
// The workbench's view of a core session (session.json + images/, README "Session file"),
// the format `detect`, `calibrate`, `simulate` and `acquire` write: recognising one,
// bringing its samples to the state the solver needs (detection, intrinsics, one
// camera_from_target per image — in a worker, it takes seconds), and mapping it to the
// document's samples, camera and target.

#include "base/Progress.h"
#include "base/Status.h"
#include "session/Session.h"
#include "widgets/SnapshotFactory.h"

#include <QString>

#include <string>
#include <vector>

namespace hew::gui {

// `path` is a session file (JSON with "schema_version") or a folder holding session.json;
// fills the session file's path.
bool isCoreSessionPath(const QString& path, QString* sessionFile);

// Whether any sample still needs detection or a camera pose.
bool needsPreparation(const session::Session& s);

// Loads the session and runs detection, intrinsic calibration (when the session has no
// intrinsics) and pose estimation on the samples that need them. Nothing is written: the
// document is marked modified and the user saves. `summary` gets one line per step.
Expected<session::Session> prepareCoreSession(const std::string& sessionFile, ProgressSink& progress,
                                              const StopToken& stop, std::string* summary);
// The same on a session in memory (after a new sample was recorded into it).
Status prepareCoreSession(session::Session& s, const std::string& sessionFile, ProgressSink& progress,
                          const StopToken& stop, std::string* summary);

struct CoreSessionView {
  handeye::Setup setup = handeye::Setup::EyeInHand;
  std::vector<widgets::SampleInput> samples;
  widgets::CameraIntrinsics camera;   // known = false when the session has none
  widgets::TargetLayoutView target;
};
// Samples in session order: detected with a pose → used; excluded → excluded with the
// reason; rejected or pending → rejected with the reason.
CoreSessionView viewOfCoreSession(const session::Session& s, const QString& sessionDir);

}  // namespace hew::gui
