#pragma once
// "Take sample" (issue 7): reads the robot pose, grabs a frame whose exposure started after
// that read (older buffered frames dropped), reads the pose again and refuses the sample,
// with the reason, when the robot moved in between beyond a tolerance. The sample is
// written atomically: images/<id>.png through a temporary file and a rename, then the
// session file (atomic save); if the session cannot be saved the image is removed again,
// so a failure never leaves a session sample without its image or a pose without its
// image. (A crash between the two renames can leave an unreferenced images/<id>.png, which
// the next sample with that id overwrites.)

#include "acquisition/CameraSource.h"
#include "acquisition/RobotPoseSource.h"
#include "base/Status.h"
#include "session/Session.h"

#include <string>

namespace hew::acquisition {

struct RecorderOptions {
  double maxMotionDeg = 0.05, maxMotionMm = 0.2;  // between the two pose reads
  double frameTimeoutS = 2.0;
  // A sample whose robot pose is within both of these of an existing sample's is taken with
  // a warning: it adds almost nothing to the calibration (a sample is kept: the user may
  // retake on purpose).
  double duplicateDeg = 1.0, duplicateMm = 2.0;
  bool check(std::string* why) const;
};

struct RecordedSample {
  session::Sample sample;  // as added to the session (state pending)
  double poseStampS = 0, frameStampS = 0;
  double motionDeg = 0, motionMm = 0;  // between the two pose reads
  uint64_t frameIndex = 0;
  std::string imagePath;  // absolute path of the written image
  cv::Mat image;          // the frame as written
  std::string warning;    // empty, or why the sample is of little use (duplicatePoseWarning)
};

// "" or, when `baseFromGripper` lies within `maxDeg` and `maxMm` of a sample of `s`, a
// warning naming the nearest such sample and what to do.
std::string duplicatePoseWarning(const session::Session& s, const geometry::Rigid3& baseFromGripper,
                                 double maxDeg, double maxMm);

// The next free sample id of the session: 3 digits after the largest numeric id ("001", ...).
std::string nextSampleId(const session::Session& s);

// On any failure nothing is added to `s` and the files are as before.
Expected<RecordedSample> takeSample(session::Session& s, const std::string& sessionPath,
                                    CameraSource& camera, RobotPoseSource& robot,
                                    const RecorderOptions& o);

}  // namespace hew::acquisition
