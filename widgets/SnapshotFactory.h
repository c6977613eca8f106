#pragma once
// Builds the SceneSnapshot that the views and the report draw, from a core session and its
// last calibration result. Qt-free and VTK-free: the GUI's workers call it, the report calls
// it directly. It decides nothing: sample verdicts come from core/session's assessment, the
// motions from the solver's own motion set (report diagnostics, or the same motion set
// without solving for an unsolved session), projections from the session's camera model
// with its distortion.

#include "session/CalibrationResult.h"
#include "session/Session.h"
#include "widgets/SceneSnapshot.h"

#include <string>

namespace hew::widgets {

struct SnapshotInput {
  const session::Session* session = nullptr;  // required
  std::string sessionDir;                     // resolves relative image paths
  std::string title;
  const session::CalibrationResult* result = nullptr;  // the last calibration, or null
  int method = -1;  // index into result->report->results shown; −1 = the recommended one
  int selectedSample = -1;
  size_t maxMotions = 2000;  // motions drawn (all when fewer; the inconsistent ones first)
};

SceneSnapshot makeSnapshot(const SnapshotInput& input);

// The camera drawn when a session has no intrinsics: 640×480, f = 600 px (labelled nominal).
camera::CameraIntrinsics nominalCamera();

}  // namespace hew::widgets
