#include "selfcalib/SelfCalibration.h"

#include "selfcalib/RoughStart.h"

#include <sstream>

namespace hew::selfcalib {

namespace {

Intrinsics5 defaultIntrinsics(const SelfCalibOptions& o) {
  if (o.initialIntrinsics) return *o.initialIntrinsics;
  const double f = std::max(o.imageWidth, o.imageHeight);
  return {f, f, 0.0, 0.5 * (o.imageWidth - 1), 0.5 * (o.imageHeight - 1)};
}

Status checkInputs(const SelfCalibOptions& o, const TrackSet& tracks,
                   const std::vector<geometry::Rigid3>& poses) {
  if (std::string why; !o.check(&why)) return Status::invalidInput(why);
  if (static_cast<int>(poses.size()) != tracks.imageCount)
    return Status::invalidInput("one robot pose per image is needed (" +
                                std::to_string(poses.size()) + " poses, " +
                                std::to_string(tracks.imageCount) + " images)");
  if (tracks.imageCount < 3)
    return Status::degenerate("self-calibration needs at least 3 robot positions (thesis §3.3)");
  for (const auto& t : tracks.tracks)
    if (t.images.size() != t.pixels.size())
      return Status::invalidInput("a track has unequal image and pixel lists");
  return Status::ok();
}

// Step 4: the Euclidean bundle from the start in `r`, then the final values.
Status finish(const SelfCalibOptions& o, const TrackSet& tracks,
              const std::vector<geometry::Rigid3>& motions, SelfCalibResult& r,
              ProgressSink& progress, const StopToken& stop) {
  if (stop.stopRequested()) return Status::cancelled("stopped before the Euclidean bundle");
  r.perImageRmsPx =
      perImageRms(tracks, motions, r.intrinsics, r.cameraFromGripper, r.pointsInGripper, &r.rmsPx);
  if (!o.euclideanBundle) return Status::ok();
  progress.report(0.8, "Euclidean bundle adjustment");
  auto b = euclideanBundle(tracks, motions, r.intrinsics, r.cameraFromGripper, r.pointsInGripper,
                           o.bundle);
  if (!b) return b.status();
  r.bundle = *b;
  r.intrinsics = b->intrinsics;
  r.cameraFromGripper = b->cameraFromGripper;
  r.pointsInGripper = b->pointsInGripper;
  r.perImageRmsPx = b->perImageRmsPx;
  r.rmsPx = b->rmsAfterPx;
  progress.report(1.0, "done");
  return Status::ok();
}

Expected<SelfCalibResult> planarPath(const SelfCalibOptions& o, const TrackSet& tracks,
                                     const std::vector<geometry::Rigid3>& motions,
                                     SelfCalibResult r, ProgressSink& progress,
                                     const StopToken& stop) {
  r.path = "planar";
  if (!o.euclideanBundle)
    return Status::degenerate(
        "the tracks are coplanar (one homography fits every image to " +
        std::to_string(r.planarityRmsPx) +
        " px): eq. 3.6 needs a projective reconstruction, which a plane does not have; "
        "enable the Euclidean bundle or add points off the plane");
  progress.report(0.3, "planar scene: homography start");
  auto start = roughStart(tracks, motions, r.startIntrinsics, true);
  if (!start) return start.status();
  r.startCameraFromGripper = start->cameraFromGripper;
  r.intrinsics = r.startIntrinsics;
  r.cameraFromGripper = start->cameraFromGripper;
  r.pointsInGripper = start->pointsInGripper;
  if (Status st = finish(o, tracks, motions, r, progress, stop); !st) return st;
  return r;
}

Expected<SelfCalibResult> projectivePath(const SelfCalibOptions& o, const TrackSet& tracks,
                                         const std::vector<geometry::Rigid3>& motions,
                                         SelfCalibResult r, ProgressSink& progress,
                                         const StopToken& stop) {
  r.path = "projective";
  if (o.initialCameraFromGripper) {
    r.startCameraFromGripper = *o.initialCameraFromGripper;
  } else {
    auto start = roughStart(tracks, motions, r.startIntrinsics, false);
    if (!start) return start.status();
    r.startCameraFromGripper = start->cameraFromGripper;
  }
  progress.report(0.5, "eq. 3.6: linear and nonlinear steps");
  const Matrix34 mApprox =
      r.startIntrinsics.matrix() * r.startCameraFromGripper.matrix().topRows<3>();  // M̃ = C̃ X̃
  CollineationOptions co = o.collineation;
  co.pixelNormalisation = hartleyNormalisation(tracks);
  auto y = solveCollineation(r.projective.cameras, motions, mApprox, co);
  if (!y) return y.status();
  r.collineation = *y;
  auto up = upgradeToMetric(r.projective, y->projectiveFromGripper1);
  if (!up) return up.status();
  r.upgrade = *up;
  r.intrinsics = up->camera.intrinsics;
  r.cameraFromGripper = up->camera.cameraFromGripper;
  r.pointsInGripper = up->pointsInGripper;
  if (Status st = finish(o, tracks, motions, r, progress, stop); !st) return st;
  return r;
}

Expected<SelfCalibResult> begin(const SelfCalibOptions& o, const TrackSet& tracks,
                                const std::vector<geometry::Rigid3>& poses,
                                std::vector<geometry::Rigid3>* motions) {
  if (Status st = checkInputs(o, tracks, poses); !st) return st;
  SelfCalibResult r;
  *motions = gripperMotionsFromFirst(poses);
  if (Status st = checkUniqueness(*motions, o.uniqueness, &r.uniqueness); !st) return st;
  r.startIntrinsics = defaultIntrinsics(o);
  r.planarityRmsPx = planarityRmsPx(tracks);
  return r;
}

}  // namespace

bool SelfCalibOptions::check(std::string* why) const {
  if (!uniqueness.check(why) || !projective.check(why) || !collineation.check(why) ||
      !bundle.check(why))
    return false;
  if (!initialIntrinsics && (imageWidth <= 0 || imageHeight <= 0)) {
    if (why) *why = "without initial intrinsics the image size is needed";
    return false;
  }
  if (!(planarityPx >= 0.0)) {
    if (why) *why = "planarityPx must be non-negative";
    return false;
  }
  return true;
}

Expected<SelfCalibResult> runSelfCalibration(const SelfCalibOptions& o, const TrackSet& tracks,
                                             const std::vector<geometry::Rigid3>& poses,
                                             ProgressSink& progress, const StopToken& stop) {
  std::vector<geometry::Rigid3> motions;
  auto r = begin(o, tracks, poses, &motions);
  if (!r) return r.status();
  if (r->planarityRmsPx < o.planarityPx)
    return planarPath(o, tracks, motions, std::move(*r), progress, stop);
  auto p = reconstructProjective(tracks, o.projective, progress, stop);
  if (!p) return p.status();
  r->projective = *p;
  if (stop.stopRequested()) return Status::cancelled("stopped after the projective reconstruction");
  return projectivePath(o, tracks, motions, std::move(*r), progress, stop);
}

Expected<SelfCalibResult> runSelfCalibrationFromProjective(
    const SelfCalibOptions& o, const TrackSet& tracks, const ProjectiveReconstruction& projective,
    const std::vector<geometry::Rigid3>& poses, ProgressSink& progress, const StopToken& stop) {
  std::vector<geometry::Rigid3> motions;
  auto r = begin(o, tracks, poses, &motions);
  if (!r) return r.status();
  if (projective.cameras.size() != motions.size() ||
      projective.points.size() != tracks.tracks.size())
    return Status::invalidInput("the projective reconstruction does not match the tracks");
  r->projective = projective;
  r->projective.rmsPx = projectiveRmsPx(tracks, projective);
  return projectivePath(o, tracks, motions, std::move(*r), progress, stop);
}

}  // namespace hew::selfcalib
