#pragma once
// Intrinsics in the formats users have:
//   OpenCV FileStorage YAML/XML   camera_matrix + distortion_coefficients (also K/D,
//                                 cameraMatrix/distCoeffs), image_width, image_height
//   ROS camera_info YAML          camera_matrix {rows, cols, data}, distortion_model,
//                                 distortion_coefficients {data}, image_width, image_height
//   ViSP camera XML               <camera><model><px> <py> <u0> <v0> [<kud>] (vpXmlParserCamera);
//                                 the model with distortion is preferred, kud becomes k1.

#include "base/Status.h"
#include "camera/CameraIntrinsics.h"

#include <string>

namespace hew::camera {

enum class IntrinsicsFormat { Auto, OpenCv, RosCameraInfo, VispXml };

Expected<CameraIntrinsics> loadIntrinsics(const std::string& path,
                                          IntrinsicsFormat format = IntrinsicsFormat::Auto);
// OpenCV FileStorage (YAML or XML from the extension), the keys of OpenCV's samples.
Status saveIntrinsicsOpenCv(const std::string& path, const CameraIntrinsics& intrinsics);
Status saveRosCameraInfo(const std::string& path, const CameraIntrinsics& intrinsics,
                         const std::string& cameraName = "camera");

}  // namespace hew::camera
