#pragma once
// Shared checks and result assembly of the point-based pose methods (internal).

#include "base/Status.h"
#include "pose/PinholeIntrinsics.h"
#include "pose/PoseTypes.h"
#include "pose/detail/PointIteration.h"

#include <Eigen/Core>

#include <vector>

namespace hew::pose::detail {

// Sizes, finite values, at least 4 points, valid intrinsics and options.
Status checkPointInput(const std::vector<Eigen::Vector3d>& pointsInObject,
                       const std::vector<Eigen::Vector2d>& pixels,
                       const PinholeIntrinsics& intrinsics, const PoseOptions& options);

// From the iteration's outcome to a PoseResult with pixel errors, the coplanar solutions
// and the ambiguity flag; failures become a Status.
Expected<PoseResult> pointResult(const PointIterationResult& iteration,
                                 const std::vector<Eigen::Vector3d>& pointsInObject,
                                 const std::vector<Eigen::Vector2d>& pixels,
                                 const PinholeIntrinsics& intrinsics, const PoseOptions& options,
                                 const char* method);

// Refuse a pose whose RMS reprojection error exceeds options.maxReprojectionRmsPx.
Expected<PoseResult> acceptFit(PoseResult result, const PoseOptions& options);

// Run one linear iteration on pixel input.
Expected<PoseResult> linearPointPose(Projection projection,
                                     const std::vector<Eigen::Vector3d>& pointsInObject,
                                     const std::vector<Eigen::Vector2d>& pixels,
                                     const PinholeIntrinsics& intrinsics,
                                     const PoseOptions& options, const char* method);

}  // namespace hew::pose::detail
