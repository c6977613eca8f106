#include "targets/TargetSpec.h"

#include "targets/ArucoDictionary.h"

#include <cmath>
#include <sstream>

namespace hew::targets {

namespace {
struct TypeName {
  TargetType type;
  const char* name;
};
constexpr TypeName kTypeNames[] = {{TargetType::Chessboard, "chessboard"},
                                   {TargetType::Charuco, "charuco"},
                                   {TargetType::ArucoGrid, "aruco-grid"},
                                   {TargetType::AprilGrid, "aprilgrid"},
                                   {TargetType::AprilTag, "apriltag"},
                                   {TargetType::CircleGrid, "circles"},
                                   {TargetType::AsymmetricCircleGrid, "acircles"}};

bool fail(std::string* why, const std::string& m) {
  if (why) *why = m;
  return false;
}
bool positive(double v) { return std::isfinite(v) && v > 0.0; }
}  // namespace

const char* targetTypeName(TargetType type) {
  for (const auto& t : kTypeNames)
    if (t.type == type) return t.name;
  return "unknown";
}

std::optional<TargetType> targetTypeFromName(const std::string& name) {
  for (const auto& t : kTypeNames)
    if (name == t.name) return t.type;
  if (name == "aruco") return TargetType::ArucoGrid;
  if (name == "circles-asymmetric" || name == "asymmetric-circles")
    return TargetType::AsymmetricCircleGrid;
  return std::nullopt;
}

const char* chessboardDetectorName(ChessboardDetector d) {
  return d == ChessboardDetector::Classic ? "classic" : "sb";
}

std::optional<ChessboardDetector> chessboardDetectorFromName(const std::string& name) {
  if (name == "classic") return ChessboardDetector::Classic;
  if (name == "sb") return ChessboardDetector::SectorBased;
  return std::nullopt;
}

bool TargetSpec::check(std::string* why) const {
  if (rows < 1 || cols < 1 || rows > 200 || cols > 200)
    return fail(why, "target rows and cols must be between 1 and 200 (got " + std::to_string(rows) +
                         " x " + std::to_string(cols) + ")");
  switch (type) {
    case TargetType::Chessboard:
      if (rows < 2 || cols < 2)
        return fail(
            why,
            "a chessboard needs at least 2 x 2 inner corners (rows and cols count inner corners)");
      if (rows == cols)
        return fail(
            why,
            "a chessboard with as many inner-corner rows as columns has no defined orientation: "
            "use a board with rows != cols (e.g. 9 x 6)");
      if (!positive(squareSize))
        return fail(why, "chessboard square size must be > 0 m (--square)");
      return true;
    case TargetType::Charuco:
      if (rows < 2 || cols < 2) return fail(why, "a ChArUco board needs at least 2 x 2 squares");
      if (!positive(squareSize)) return fail(why, "ChArUco square size must be > 0 m (--square)");
      if (!positive(markerSize) || markerSize >= squareSize)
        return fail(why, "ChArUco marker size must be > 0 and smaller than the square (--marker)");
      if (!arucoDictionaryFromName(dictionary))
        return fail(why, "unknown ArUco dictionary '" + dictionary +
                             "' (e.g. DICT_4X4_50, DICT_5X5_100, DICT_6X6_250)");
      if (arucoDictionarySize(dictionary) < (rows * cols) / 2 + 1)
        return fail(why, "dictionary " + dictionary + " has too few markers for a " +
                             std::to_string(cols) + " x " + std::to_string(rows) +
                             " ChArUco board");
      return true;
    case TargetType::ArucoGrid:
      if (!positive(markerSize)) return fail(why, "ArUco marker size must be > 0 m (--marker)");
      if (!(spacing >= 0.0) || !std::isfinite(spacing))
        return fail(why, "ArUco grid spacing must be >= 0 m");
      if (!arucoDictionaryFromName(dictionary))
        return fail(why, "unknown ArUco dictionary '" + dictionary + "' (e.g. DICT_4X4_50)");
      if (firstId < 0 || arucoDictionarySize(dictionary) < firstId + rows * cols)
        return fail(why, "dictionary " + dictionary + " has too few markers for this grid");
      return true;
    case TargetType::AprilGrid:
    case TargetType::AprilTag:
      if (!positive(markerSize)) return fail(why, "AprilTag size must be > 0 m (--size)");
      if (!isAprilTagFamily(dictionary))
        return fail(
            why,
            "unknown AprilTag family '" + dictionary +
                "' (tag36h11, tag25h9, tag16h5, tagCircle21h7, tagCircle49h12, tagStandard41h12, "
                "tagStandard52h13, tagCustom48h12)");
      if (type == TargetType::AprilGrid &&
          (!(spacing > 0.0) || !std::isfinite(spacing) || spacing > 2.0))
        return fail(
            why,
            "AprilGrid spacing is Kalibr's tagSpacing ratio (gap / tag size), typically 0.3; got " +
                std::to_string(spacing));
      if (type == TargetType::AprilTag && (rows != 1 || cols != 1))
        return fail(why,
                    "a single AprilTag has rows = cols = 1; use --target aprilgrid for a grid");
      return true;
    case TargetType::CircleGrid:
    case TargetType::AsymmetricCircleGrid:
      if (rows < 2 || cols < 2) return fail(why, "a circle grid needs at least 2 x 2 circles");
      if (!positive(squareSize)) return fail(why, "circle spacing must be > 0 m (--square)");
      if (markerSize < 0.0 || !std::isfinite(markerSize))
        return fail(why, "circle diameter must be >= 0 m");
      return true;
  }
  return fail(why, "unknown target type");
}

std::string TargetSpec::describe() const {
  std::ostringstream s;
  s << targetTypeName(type) << ' ' << cols << 'x' << rows;
  switch (type) {
    case TargetType::Chessboard:
      s << " inner corners, square " << squareSize << " m, detector "
        << chessboardDetectorName(chessboardDetector);
      break;
    case TargetType::Charuco:
      s << " squares, square " << squareSize << " m, marker " << markerSize << " m, " << dictionary
        << (legacyCharuco ? " (legacy layout)" : "");
      break;
    case TargetType::ArucoGrid:
      s << " markers, marker " << markerSize << " m, gap " << spacing << " m, " << dictionary;
      break;
    case TargetType::AprilGrid:
      s << " tags, tag " << markerSize << " m, spacing ratio " << spacing << ", " << dictionary;
      break;
    case TargetType::AprilTag:
      s << " tag " << markerSize << " m, " << dictionary << " id " << firstId;
      break;
    default:
      s << " circles, spacing " << squareSize << " m";
  }
  return s.str();
}

}  // namespace hew::targets
