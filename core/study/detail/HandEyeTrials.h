#pragma once
// The trials of one hand-eye study case (HandEyeStudy.h): every method's accumulated errors.

#include "base/Progress.h"
#include "geometry/Rigid3.h"
#include "study/HandEyeStudy.h"

#include <random>
#include <string>
#include <vector>

namespace hew::study::detail {

struct MethodAccumulator {
  std::string method;
  double sumRot2 = 0.0, sumTr2 = 0.0;
  int count = 0, failures = 0;
  int coverageHits = 0, coverageTotal = 0;
  // estimate and truth: camera_from_gripper (the thesis' X).
  void add(const geometry::Rigid3& estimate, const geometry::Rigid3& truth);
};

// Runs `trials` configurations of case `c`; false when `stop` was requested (the
// accumulators are then incomplete).
bool runHandEyeCase(const HandEyeCase& c, int trials, std::mt19937& rng, const StopToken& stop,
                    std::vector<MethodAccumulator>* out);

}  // namespace hew::study::detail
