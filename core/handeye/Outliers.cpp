#include "handeye/Outliers.h"

#include "base/NumberFormat.h"
#include "geometry/Rotation.h"
#include "geometry/Units.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>

namespace hew::handeye {

namespace {

using geometry::Rigid3;

// The fit of the samples `use` (indices), warm-started at handEye0.
struct Fitter {
  const std::vector<PoseSample>& samples;
  const HandEyeOptions& o;
  const StopToken& stop;

  Expected<MaximumLikelihoodResult> fit(const std::vector<size_t>& use, const Rigid3& handEye0,
                                        bool leaveOneOut = false) const {
    std::vector<PoseSample> subset;
    subset.reserve(use.size());
    MaximumLikelihoodOptions mo;
    mo.setup = o.setup;
    mo.noise = o.noise;
    mo.noise.cameraAtOnePx.clear();
    mo.estimate = o.noiseEstimation;
    mo.leaveOneOut = leaveOneOut;
    mo.stop = &stop;
    for (size_t i : use) {
      subset.push_back(samples[i]);
      if (!o.noise.cameraAtOnePx.empty())
        mo.noise.cameraAtOnePx.push_back(o.noise.cameraAtOnePx[i]);
    }
    return solveMaximumLikelihood(subset, handEye0, mo);
  }
  const Matrix6d* camera(size_t i) const {
    return o.noise.cameraAtOnePx.empty() ? nullptr : &o.noise.cameraAtOnePx[i];
  }
  SampleTest test(size_t i, const MaximumLikelihoodResult& others) const {
    SampleTest t;
    t.id = samples[i].id;
    t.mahalanobis2 = predictionMahalanobis2(samples[i], others, o.setup, camera(i));
    t.sigmas = sigmasOfChiSquare6(t.mahalanobis2);
    const SamplePrediction p = predictSample(samples[i], o.setup, others.handEye, others.world);
    t.rotationDeg = p.rotationDeg;
    t.translationM = p.translationM;
    return t;
  }
};

std::vector<size_t> without(const std::vector<size_t>& v, size_t k) {
  std::vector<size_t> out;
  out.reserve(v.size());
  for (size_t x : v)
    if (x != k) out.push_back(x);
  return out;
}

// The first estimate for the fits: the weighted quaternion method on every sample.
Expected<Rigid3> closedFormStart(const std::vector<PoseSample>& samples, const HandEyeOptions& o,
                                 const StopToken& stop) {
  HandEyeOptions co = o;
  co.methods = {Method::QuaternionWeighted};
  co.validate = false;
  co.computeUncertainty = false;
  NullProgress quiet;
  auto r = solveHandEye(samples, co, quiet, stop);
  if (!r) return r.status();
  if (r->results.empty() || !r->results[0].ok)
    return Status::degenerate(r->results.empty() ? "no result" : r->results[0].error);
  return r->results[0].handEye;
}

}  // namespace

bool OutlierOptions::check(std::string* why) const {
  if (!(familyTailProbability > 0.0 && familyTailProbability < 0.5)) {
    if (why) *why = "outlier tail probability must be in (0, 0.5)";
    return false;
  }
  if (!(maxFraction >= 0.0 && maxFraction < 0.5)) {
    if (why) *why = "the largest share of outliers must be in [0, 0.5)";
    return false;
  }
  return true;
}

double sigmasOfChiSquare6(double m2) {
  if (!(m2 > 0.0)) return 0.0;
  const double h = 0.5 * std::min(m2, 1400.0);
  const double tail = std::exp(-h) * (1.0 + h + 0.5 * h * h);  // P(χ²₆ > m2)
  if (tail <= 0.0) return 50.0;
  // The two-sided normal deviate z with erfc(z / √2) = tail, by bisection.
  double lo = 0.0, hi = 50.0;
  for (int k = 0; k < 80; ++k) {
    const double mid = 0.5 * (lo + hi);
    (std::erfc(mid / std::sqrt(2.0)) > tail ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

Expected<OutlierScreening> screenOutliers(const std::vector<PoseSample>& samples,
                                          const HandEyeOptions& o, const OutlierOptions& oo,
                                          const StopToken& stop) {
  std::string why;
  if (!oo.check(&why)) return Status::invalidInput(why);
  const size_t n = samples.size();
  OutlierScreening out;
  out.threshold =
      chiSquare6Quantile(oo.familyTailProbability / static_cast<double>(std::max<size_t>(n, 1)));
  auto start = closedFormStart(samples, o, stop);
  if (!start) return start.status();
  const std::set<std::string> keep(oo.keep.begin(), oo.keep.end());
  const auto flaggedIds = inconsistentSamples(samples, o, stop);
  if (stop.stopRequested()) return Status::cancelled("the outlier screening was cancelled");
  const std::set<std::string> flagged(flaggedIds.begin(), flaggedIds.end());
  const Fitter fitter{samples, o, stop};
  std::vector<size_t> used, held;
  for (size_t i = 0; i < n; ++i)
    (flagged.count(samples[i].id) && !keep.count(samples[i].id) ? held : used).push_back(i);
  if (used.size() < oo.minSamples) {  // too few left: screen them all by the statistics
    used.clear();
    held.clear();
    for (size_t i = 0; i < n; ++i) used.push_back(i);
  }
  auto fit = fitter.fit(used, *start);
  if (!fit) return fit.status();
  const size_t maxOut = static_cast<size_t>(std::floor(oo.maxFraction * static_cast<double>(n)));
  std::vector<SampleTest> tests(n);
  for (;;) {
    // Each used sample against the fit of the others: re-fitted up to kRefitSamples, beyond
    // by the fit's leave-one-out downdate (one sample then moves the noise estimate little).
    constexpr size_t kRefitSamples = 60;
    size_t worst = n;
    std::optional<MaximumLikelihoodResult> downdated;
    if (used.size() > kRefitSamples) {
      auto f = fitter.fit(used, fit->handEye, true);
      if (!f) return f.status();
      downdated = std::move(*f);
    }
    for (size_t k = 0; k < used.size(); ++k) {
      const size_t i = used[k];
      if (stop.stopRequested()) return Status::cancelled("cancelled");
      if (downdated) {
        const auto& p = downdated->leaveOneOut[k];
        tests[i].mahalanobis2 = p.mahalanobis2;
        tests[i].sigmas = sigmasOfChiSquare6(p.mahalanobis2);
        tests[i].rotationDeg = p.rotationDeg;
        tests[i].translationM = p.translationM;
      } else {
        auto others = fitter.fit(without(used, i), fit->handEye);
        if (!others) continue;  // the others alone are degenerate: this sample is needed
        tests[i] = fitter.test(i, *others);
      }
      if (!keep.count(samples[i].id) &&
          (worst == n || tests[i].mahalanobis2 > tests[worst].mahalanobis2))
        worst = i;
    }
    const bool room = used.size() > oo.minSamples && held.size() < maxOut;
    if (worst == n || tests[worst].mahalanobis2 <= out.threshold || !room) break;
    held.push_back(worst);
    used = without(used, worst);
    auto refit = fitter.fit(used, fit->handEye);
    if (!refit) return refit.status();
    fit = std::move(refit);
  }
  // The held-out samples against the final fit: those that agree are used again.
  std::vector<size_t> stillOut;
  for (size_t i : held) {
    tests[i] = fitter.test(i, *fit);
    if (tests[i].mahalanobis2 <= out.threshold && !stop.stopRequested()) {
      used.push_back(i);
    } else {
      stillOut.push_back(i);
    }
  }
  if (stillOut.size() != held.size()) {
    std::sort(used.begin(), used.end());
    auto refit = fitter.fit(used, fit->handEye);
    if (refit) fit = std::move(refit);
  }
  for (size_t i = 0; i < n; ++i) {
    tests[i].id = samples[i].id;
    tests[i].breaksInvariants = flagged.count(samples[i].id) != 0;
  }
  const size_t kept = used.size();
  for (size_t i : stillOut) {
    SampleTest& t = tests[i];
    t.outlier = true;
    t.reason = "outlier: the other " + std::to_string(kept) + " samples predict its pose " +
               formatFixed(t.rotationDeg, 2) + "° / " + formatFixed(t.translationM * 1000.0, 1) +
               " mm away, " + formatFixed(t.sigmas, 1) + "σ of the estimated noise (threshold " +
               formatFixed(sigmasOfChiSquare6(out.threshold), 1) + "σ for " + std::to_string(n) +
               " samples)";
    if (t.breaksInvariants) t.reason += "; its motions also break the screw invariants";
  }
  out.outliers = stillOut;
  std::sort(out.outliers.begin(), out.outliers.end());
  out.tests = std::move(tests);
  out.noise = fit->noise;
  return out;
}

}  // namespace hew::handeye
