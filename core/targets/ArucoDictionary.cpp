#include "targets/ArucoDictionary.h"

#include <utility>

namespace hew::targets {

namespace {
const std::pair<const char*, int> kDictionaries[] = {
    {"DICT_4X4_50", cv::aruco::DICT_4X4_50},
    {"DICT_4X4_100", cv::aruco::DICT_4X4_100},
    {"DICT_4X4_250", cv::aruco::DICT_4X4_250},
    {"DICT_4X4_1000", cv::aruco::DICT_4X4_1000},
    {"DICT_5X5_50", cv::aruco::DICT_5X5_50},
    {"DICT_5X5_100", cv::aruco::DICT_5X5_100},
    {"DICT_5X5_250", cv::aruco::DICT_5X5_250},
    {"DICT_5X5_1000", cv::aruco::DICT_5X5_1000},
    {"DICT_6X6_50", cv::aruco::DICT_6X6_50},
    {"DICT_6X6_100", cv::aruco::DICT_6X6_100},
    {"DICT_6X6_250", cv::aruco::DICT_6X6_250},
    {"DICT_6X6_1000", cv::aruco::DICT_6X6_1000},
    {"DICT_7X7_50", cv::aruco::DICT_7X7_50},
    {"DICT_7X7_100", cv::aruco::DICT_7X7_100},
    {"DICT_7X7_250", cv::aruco::DICT_7X7_250},
    {"DICT_7X7_1000", cv::aruco::DICT_7X7_1000},
    {"DICT_ARUCO_ORIGINAL", cv::aruco::DICT_ARUCO_ORIGINAL},
    {"DICT_APRILTAG_16h5", cv::aruco::DICT_APRILTAG_16h5},
    {"DICT_APRILTAG_25h9", cv::aruco::DICT_APRILTAG_25h9},
    {"DICT_APRILTAG_36h10", cv::aruco::DICT_APRILTAG_36h10},
    {"DICT_APRILTAG_36h11", cv::aruco::DICT_APRILTAG_36h11}};
}  // namespace

std::optional<int> arucoDictionaryFromName(const std::string& name) {
  for (const auto& [n, v] : kDictionaries)
    if (name == n) return v;
  return std::nullopt;
}

cv::Ptr<cv::aruco::Dictionary> arucoDictionary(const std::string& name) {
  auto id = arucoDictionaryFromName(name);
  if (!id) return {};
  return cv::aruco::getPredefinedDictionary(*id);
}

int arucoDictionarySize(const std::string& name) {
  auto d = arucoDictionary(name);
  return d ? d->bytesList.rows : 0;
}

bool isAprilTagFamily(const std::string& f) {
  return f == "tag36h11" || f == "tag25h9" || f == "tag16h5" || f == "tag36h10" ||
         f == "tagCircle21h7" || f == "tagCircle49h12" || f == "tagStandard41h12" ||
         f == "tagStandard52h13" || f == "tagCustom48h12";
}

}  // namespace hew::targets
