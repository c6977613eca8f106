#include "pose/PoseTypes.h"

#include <cmath>

namespace hew::pose {

bool PoseOptions::check(std::string* why) const {
  auto fail = [why](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(epsilonTolerance > 0.0) || !std::isfinite(epsilonTolerance))
    return fail("epsilonTolerance must be a positive number");
  if (maxIterations < 1) return fail("maxIterations must be at least 1");
  if (!(planarityThreshold >= 0.0 && planarityThreshold < 1.0))
    return fail("planarityThreshold must be in [0, 1)");
  if (!(collinearityThreshold > 0.0 && collinearityThreshold < 1.0))
    return fail("collinearityThreshold must be in (0, 1)");
  if (coplanarStallIterations < 0) return fail("coplanarStallIterations must be >= 0 (0 disables)");
  if (!(ambiguityThresholdPx > 0.0)) return fail("ambiguityThresholdPx must be positive");
  if (!(maxReprojectionRmsPx >= 0.0)) return fail("maxReprojectionRmsPx must be >= 0 (0 disables)");
  if (nonlinearMaxIterations < 1) return fail("nonlinearMaxIterations must be at least 1");
  return true;
}

}  // namespace hew::pose
