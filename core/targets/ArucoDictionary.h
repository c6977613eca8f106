#pragma once
// Names of OpenCV ArUco dictionaries and AprilTag families.

#include <opencv2/aruco/dictionary.hpp>

#include <optional>
#include <string>

namespace hew::targets {

// "DICT_4X4_50" → cv::aruco::DICT_4X4_50 (also "DICT_APRILTAG_36h11", "DICT_ARUCO_ORIGINAL").
std::optional<int> arucoDictionaryFromName(const std::string& name);
cv::Ptr<cv::aruco::Dictionary> arucoDictionary(const std::string& name);  // null if unknown
int arucoDictionarySize(const std::string& name);                         // 0 if unknown
bool isAprilTagFamily(const std::string& family);

}  // namespace hew::targets
