#include "cli/TargetArgs.h"

namespace hew::cli {

void addTargetOptions(CLI::App* cmd, TargetArgs& a, bool required) {
  auto* t =
      cmd->add_option("--target", a.type,
                      "chessboard, charuco, aruco-grid, aprilgrid, apriltag, circles, acircles");
  if (required) t->required();
  cmd->add_option(
      "--cols", a.cols,
      "chessboard: inner corners per row; charuco: squares; aprilgrid/aruco: tags; circles");
  cmd->add_option("--rows", a.rows, "the same count along the other side");
  cmd->add_option("--square", a.square, "chessboard/charuco square side, circle spacing (m)");
  cmd->add_option("--marker", a.marker, "charuco/aruco marker side (m); circle diameter");
  cmd->add_option("--size", a.size, "AprilTag side (outer black border, m)");
  cmd->add_option("--spacing", a.spacing,
                  "aruco-grid: gap between markers (m); aprilgrid: Kalibr tagSpacing ratio");
  cmd->add_option("--dictionary", a.dictionary,
                  "ArUco dictionary (DICT_4X4_50, DICT_5X5_100, ...)");
  cmd->add_option("--family", a.family,
                  "AprilTag family (tag36h11, tag25h9, tag16h5, tagStandard41h12, ...)");
  cmd->add_option("--first-id,--tag-id", a.firstId,
                  "first marker id (grids) or the tag's id (apriltag)");
  cmd->add_flag("--legacy", a.legacy,
                "ChArUco printed by OpenCV <= 4.5 (even rows: marker in the top-left square)");
  cmd->add_option("--detector", a.detector,
                  "chessboard detector: classic (findChessboardCorners + cornerSubPix) or sb")
      ->capture_default_str();
}

Expected<targets::TargetSpec> TargetArgs::spec() const {
  using targets::TargetType;
  targets::TargetSpec s;
  auto type = targets::targetTypeFromName(this->type);
  if (!type)
    return Status::invalidInput(
        "--target must be chessboard, charuco, aruco-grid, aprilgrid, apriltag, circles or "
        "acircles, not '" +
        this->type + "'");
  s.type = *type;
  s.rows = rows;
  s.cols = cols;
  s.squareSize = square;
  s.markerSize = marker > 0 ? marker : size;
  s.legacyCharuco = legacy;
  auto det = targets::chessboardDetectorFromName(detector);
  if (!det) return Status::invalidInput("--detector must be classic or sb, not '" + detector + "'");
  s.chessboardDetector = *det;
  switch (s.type) {
    case TargetType::Charuco:
    case TargetType::ArucoGrid:
      s.dictionary = dictionary.empty() ? "DICT_4X4_50" : dictionary;
      s.spacing = spacing < 0 ? 0.0 : spacing;
      s.firstId = firstId == -2 ? 0 : firstId;
      break;
    case TargetType::AprilGrid:
      s.dictionary = family.empty() ? (dictionary.empty() ? "tag36h11" : dictionary) : family;
      s.spacing = spacing < 0 ? 0.3 : spacing;
      s.firstId = firstId == -2 ? 0 : firstId;
      break;
    case TargetType::AprilTag:
      s.dictionary = family.empty() ? (dictionary.empty() ? "tag36h11" : dictionary) : family;
      if (rows == 0) s.rows = 1;
      if (cols == 0) s.cols = 1;
      s.firstId = firstId == -2 ? -1 : firstId;
      break;
    default:
      break;
  }
  if (s.rows == 0 || s.cols == 0)
    return Status::invalidInput("give --cols and --rows of the target");
  std::string why;
  if (!s.check(&why)) return Status::invalidInput(why);
  return s;
}

}  // namespace hew::cli
