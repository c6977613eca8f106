#pragma once
// camera_from_target of one detection by a chosen method: OpenCV's PnP (camera/TargetPose,
// the default) or one of the thesis methods of core/pose (chapter 4: weak-perspective
// section 4.4.2, paraperspective section 4.5.2 with coplanar points section 4.5.3, the
// nonlinear method of section 4.6). A thesis method that fails on an image falls back to
// OpenCV and says so.

#include "base/Status.h"
#include "camera/CameraIntrinsics.h"
#include "camera/TargetPose.h"
#include "pose/PoseTypes.h"
#include "targets/TargetDetection.h"

#include <string>

namespace hew::session {

// "opencv" or a hew::pose method name ("paraperspective", "paraperspective-refined",
// "nonlinear", "weak-perspective", ...).
bool isTargetPoseMethod(const std::string& name);

struct SampleTargetPose {
  camera::TargetPoseResult pose;
  std::string method = "opencv";  // the method that gave the pose
  std::string fallback;           // why the chosen method was not used ("" when it was)
};

Expected<SampleTargetPose> estimateSampleTargetPose(const targets::TargetDetection& detection,
                                                    const camera::CameraIntrinsics& intrinsics,
                                                    const camera::TargetPoseOptions& options,
                                                    const std::string& method,
                                                    const pose::PoseOptions& thesisOptions = {});

}  // namespace hew::session
