#include "handeye/Validation.h"

#include "geometry/Rotation.h"
#include "geometry/Units.h"

#include <algorithm>
#include <cmath>

namespace hew::handeye {

using geometry::Rigid3;

SamplePrediction predictSample(const PoseSample& s, Setup setup, const Rigid3& handEye,
                               const Rigid3& world) {
  const Rigid3 robot = setup == Setup::EyeInHand ? s.baseFromGripper : s.baseFromGripper.inverse();
  const Rigid3 observed = robot * handEye * s.cameraFromTarget;
  SamplePrediction p;
  p.rotationDeg =
      geometry::angleBetween(world.rotation(), observed.rotation()) * geometry::kDegPerRad;
  p.translationM = (world.translation() - observed.translation()).norm();
  p.handEye = handEye;
  p.world = world;
  return p;
}

namespace {

void summarise(MethodResult& r) {
  PredictionSummary& s = r.prediction;
  s.available = !r.predictions.empty();
  if (!s.available) return;
  double r2 = 0.0, t2 = 0.0;
  for (const auto& p : r.predictions) {
    s.rotationDegMean += p.rotationDeg;
    s.translationMMean += p.translationM;
    r2 += p.rotationDeg * p.rotationDeg;
    t2 += p.translationM * p.translationM;
  }
  const double n = static_cast<double>(r.predictions.size());
  s.rotationDegMean /= n;
  s.translationMMean /= n;
  s.rotationDegRms = std::sqrt(r2 / n);
  s.translationMRms = std::sqrt(t2 / n);
}

}  // namespace

void validateMethod(const std::vector<PoseSample>& samples, const HandEyeOptions& o,
                    MotionSet resolved, MethodResult& r, const StopToken& stop) {
  if (!r.predictions.empty()) {  // the method predicted its samples itself
    summarise(r);
    return;
  }
  const size_t n = samples.size();
  const bool leaveOneOut = n <= o.maxLeaveOneOutSamples;
  const size_t folds = leaveOneOut ? n : 10;
  if (motionPairs(n - (n + folds - 1) / folds, resolved).size() > o.maxValidationMotions) {
    r.prediction.scheme = "not computed: each fold would solve more than " +
                          std::to_string(o.maxValidationMotions) + " motions";
    return;
  }
  HandEyeOptions fo = o;
  fo.methods = {r.method};
  fo.motions = resolved;
  fo.validate = false;
  fo.computeUncertainty = false;
  std::vector<SamplePrediction> predictions(n);
  NullProgress quiet;
  for (size_t f = 0; f < folds; ++f) {
    std::vector<PoseSample> train;
    std::vector<size_t> test;
    train.reserve(n);
    for (size_t i = 0; i < n; ++i)
      (i % folds == f ? test.push_back(i) : train.push_back(samples[i]));
    auto fit = solveHandEye(train, fo, quiet, stop);
    if (stop.stopRequested()) return;
    if (!fit || fit->results.empty() || !fit->results[0].ok) {
      r.prediction.scheme = "not computed: without sample " + samples[test.front()].id + ", " +
                            (fit ? fit->results[0].error : fit.status().message());
      return;
    }
    for (size_t i : test)
      predictions[i] =
          predictSample(samples[i], o.setup, fit->results[0].handEye, fit->results[0].world);
  }
  r.predictions = std::move(predictions);
  r.prediction.scheme = leaveOneOut ? "leave-one-out" : "10-fold";
  summarise(r);
}

int selectBestPrediction(const std::vector<MethodResult>& results) {
  double bestR = 1e300, bestT = 1e300;
  for (const auto& r : results)
    if (r.ok && r.prediction.available) {
      bestR = std::min(bestR, r.prediction.rotationDegMean);
      bestT = std::min(bestT, r.prediction.translationMMean);
    }
  if (bestR == 1e300) {
    std::vector<const SpreadResiduals*> spreads;
    for (const auto& r : results) spreads.push_back(r.ok ? &r.spread : nullptr);
    return selectLowestSpread(spreads);
  }
  int selected = -1;
  double bestScore = 1e300;
  for (size_t i = 0; i < results.size(); ++i) {
    const auto& r = results[i];
    if (!r.ok || !r.prediction.available) continue;
    const double score = r.prediction.rotationDegMean / std::max(bestR, 1e-12) +
                         r.prediction.translationMMean / std::max(bestT, 1e-15);
    if (score < bestScore - 1e-9) {
      bestScore = score;
      selected = static_cast<int>(i);
    }
  }
  return selected;
}

}  // namespace hew::handeye
