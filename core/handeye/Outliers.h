#pragma once
// Automatic outlier rejection for hand-eye samples (issue 12): a sample whose poses disagree
// with what the other samples predict, beyond what the estimated noise explains, is excluded.
//   1. Screening: samples most of whose motions break the screw invariants (eq. 2.22–2.23)
//      are held out of the first fit (so that a gross error does not inflate the noise
//      estimate and mask itself).
//   2. Robust refit: the maximum-likelihood fit (MaximumLikelihood.h) on the rest, then
//      backward elimination: each sample is tested against the fit of the others
//      (externally studentized, ~χ²(6)); the worst beyond the threshold is excluded and the
//      fit repeated, until none is beyond, at most maxFraction of the set is excluded, or
//      minSamples remain.
//   3. Re-inclusion: a held-out sample whose test against the final fit passes is used again.
// The threshold is the 3σ level for the whole set (Bonferroni over its n samples:
// P(χ²₆ > q) = 0.0027 / n), so that a clean set is flagged with probability 0.27 %.

#include "base/Progress.h"
#include "base/Status.h"
#include "handeye/HandEye.h"
#include "handeye/Validation.h"

#include <string>
#include <vector>

namespace hew::handeye {

struct OutlierOptions {
  double familyTailProbability = 0.0027;  // 3σ, for the whole set
  size_t minSamples = 6;                  // never fewer samples kept
  double maxFraction = 0.3;               // never more than this share excluded
  std::vector<std::string> keep;          // ids never excluded (the user included them again)
  bool check(std::string* why) const;
};

// One sample's test against the fit of the other used samples (or of the kept ones, for an
// excluded sample).
struct SampleTest {
  std::string id;
  double mahalanobis2 = 0.0;  // ~χ²(6) for a consistent sample
  double sigmas = 0.0;        // the same as the equivalent two-sided normal deviate
  double rotationDeg = 0.0;   // mismatch of the constant transform against the prediction
  double translationM = 0.0;
  bool outlier = false;
  bool breaksInvariants = false;
  std::string reason;  // for an outlier, in words
};

struct OutlierScreening {
  double threshold = 0.0;         // on mahalanobis2
  std::vector<SampleTest> tests;  // every sample, in input order
  std::vector<size_t> outliers;   // indices into the samples
  PoseNoiseModel noise;           // estimated on the kept samples
};

// `o` as for solveHandEye (setup, noise model; o.noise.cameraAtOnePx, when given, one per
// sample). Fails only when no fit is possible at all (the caller then solves without it).
Expected<OutlierScreening> screenOutliers(const std::vector<PoseSample>& samples,
                                          const HandEyeOptions& o, const OutlierOptions& oo,
                                          const StopToken& stop);

// The two-sided normal deviate with the same tail probability as χ²₆ = m2 ("4.2σ").
double sigmasOfChiSquare6(double m2);

}  // namespace hew::handeye
