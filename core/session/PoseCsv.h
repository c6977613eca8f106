#pragma once
// The CSV pose files of the `solve` command: a header line, then rows
//   id,tx,ty,tz,qx,qy,qz,qw      (metres; Hamilton quaternion x y z w)
// robot files hold base_from_gripper, camera files camera_from_target. Projection-matrix
// files hold rows id,m11,m12,m13,m14,m21,...,m34.

#include "base/Status.h"
#include "geometry/Rigid3.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace hew::session {

struct IdentifiedPose {
  std::string id;
  geometry::Rigid3 pose;
};

struct IdentifiedProjection {
  std::string id;
  Eigen::Matrix<double, 3, 4> projection;
};

// `what` names the file's content in messages ("robot poses (base_from_gripper)").
// Quaternions within 1e-3 of unit norm are normalised; others are refused.
Expected<std::vector<IdentifiedPose>> readPoseCsv(const std::string& path, const std::string& what);
Expected<std::vector<IdentifiedProjection>> readProjectionCsv(const std::string& path);

// The files' text (header line, then one line per pose, 17 significant digits).
std::string poseCsvText(const std::vector<IdentifiedPose>& poses);
std::string projectionCsvText(const std::vector<IdentifiedProjection>& projections);
// Writes atomically (temporary file renamed over the target).
Status writePoseCsv(const std::string& path, const std::vector<IdentifiedPose>& poses);
Status writeProjectionCsv(const std::string& path,
                          const std::vector<IdentifiedProjection>& projections);

// Writes `content` to `path` through a temporary file in the same folder and a rename, so
// that a crash never leaves a half-written file (AtomicFile.h: locking, symlinks, devices).
Status writeFileAtomically(const std::string& path, const std::string& content);

}  // namespace hew::session
