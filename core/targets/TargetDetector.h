#pragma once
// Detects one target in grey images. Not thread-safe (it owns an AprilTag detector): use one
// per thread, or detectBatch.

#include "base/Progress.h"
#include "base/Status.h"
#include "targets/DetectOptions.h"
#include "targets/TargetDetection.h"
#include "targets/TargetLayout.h"

#include <opencv2/core.hpp>

#include <memory>
#include <string>
#include <vector>

namespace hew::targets {

class TargetDetector {
 public:
  static Expected<std::unique_ptr<TargetDetector>> create(const TargetSpec& spec,
                                                          const DetectOptions& options = {});
  ~TargetDetector();

  const TargetLayout& layout() const { return layout_; }
  // Any 8-bit image (grey or BGR).
  TargetDetection detect(const cv::Mat& image) const;
  // Reads the file; a missing or unreadable image is found = false with the reason.
  TargetDetection detectFile(const std::string& path) const;

 private:
  TargetDetector() = default;
  TargetLayout layout_;
  DetectOptions options_;
  struct AprilState;
  std::unique_ptr<AprilState> april_;
};

// Detects every image on `threads` worker threads (0: hardware concurrency), results in the
// order of `paths`. Stops early (remaining results found = false, "cancelled") on stop.
Expected<std::vector<TargetDetection>> detectBatch(const std::vector<std::string>& paths,
                                                   const TargetSpec& spec,
                                                   const DetectOptions& options,
                                                   ProgressSink& progress, const StopToken& stop,
                                                   int threads = 0);

}  // namespace hew::targets
