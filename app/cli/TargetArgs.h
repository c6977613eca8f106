#pragma once
// Command-line description of a target, shared by import, intrinsics and target-pose:
// --target chessboard|charuco|aruco-grid|aprilgrid|apriltag|circles|acircles --cols --rows
// --square --marker --size --dictionary/--family --spacing --first-id/--tag-id --legacy
// --detector classic|sb.

#include "base/Status.h"
#include "targets/TargetSpec.h"

#include <CLI/CLI.hpp>

#include <memory>
#include <string>

namespace hew::cli {

struct TargetArgs {
  std::string type;
  int rows = 0, cols = 0;
  double square = 0, marker = 0, size = 0, spacing = -1;
  std::string dictionary, family, detector = "classic";
  int firstId = -2;  // -2: the type's default
  bool legacy = false;

  bool given() const { return !type.empty(); }
  Expected<targets::TargetSpec> spec() const;
};

// Adds the options to `cmd`; `required` makes --target mandatory.
void addTargetOptions(CLI::App* cmd, TargetArgs& args, bool required);

}  // namespace hew::cli
