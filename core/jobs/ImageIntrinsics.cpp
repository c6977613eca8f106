#include "jobs/ImageIntrinsics.h"

#include "session/SessionImport.h"
#include "targets/TargetDetector.h"

namespace hew::jobs {

bool ImageIntrinsicsOptions::check(std::string* why) const {
  if (!calibration.check(why) || !detect.check(why)) return false;
  if (threads < 0) {
    if (why) *why = "detection threads must be 0 (all cores) or more";
    return false;
  }
  return true;
}

Expected<ImageIntrinsicsOutcome> calibrateIntrinsicsFromImages(
    const std::vector<std::string>& paths, const targets::TargetSpec& target,
    const ImageIntrinsicsOptions& options, ProgressSink& progress, const StopToken& stop) {
  std::string why;
  if (!options.check(&why)) return Status::invalidInput(why);
  if (paths.empty()) return Status::invalidInput("no images to calibrate the intrinsics from");
  ImageIntrinsicsOutcome out;
  out.paths = paths;
  ScaledProgress detecting(progress, 0.0, 0.8);
  auto dets = targets::detectBatch(paths, target, options.detect, detecting, stop, options.threads);
  if (!dets) return dets.status();
  if (stop.stopRequested()) return Status::cancelled("intrinsic calibration cancelled");
  out.detections = std::move(*dets);
  for (size_t i = 0; i < out.detections.size(); ++i)
    if (!out.detections[i].found)
      out.warnings.push_back(paths[i] + ": " + out.detections[i].reason);
  const camera::ImageSizeVote size = camera::mostCommonImageSize(out.detections);
  if (size.distinctSizes == 0)
    return Status::degenerate("the target was found in none of the " +
                              std::to_string(paths.size()) +
                              " images: check the target's type, columns and rows");
  if (size.distinctSizes > 1)
    out.warnings.push_back("images of different sizes: using the most common size, " +
                           std::to_string(size.width) + "×" + std::to_string(size.height));
  progress.report(0.8, "calibrating the intrinsics (" +
                           std::string(camera::distortionModelName(options.calibration.model)) +
                           ")");
  auto r =
      camera::calibrateIntrinsics(out.detections, size.width, size.height, options.calibration);
  if (!r) return r.status();
  out.result = std::move(*r);
  progress.report(1.0, "intrinsics calibrated");
  return out;
}

SessionImages sessionImages(const session::Session& s, const std::string& sessionPath,
                            bool allowOutside) {
  SessionImages out;
  const bool outside = allowOutside || session::imagesOutsideAllowed(s);
  for (const auto& x : s.samples) {
    if (x.image.empty() || x.state == session::SampleState::Excluded) continue;
    auto path = session::containedImage(x.id, x.image, sessionPath, outside);
    if (!path) {
      out.refused.push_back(path.status().message());
      continue;
    }
    out.paths.push_back(*path);
    out.sampleIds.push_back(x.id);
  }
  return out;
}

}  // namespace hew::jobs
