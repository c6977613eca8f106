// loadIntrinsics: OpenCV YAML/XML, ROS camera_info YAML and ViSP camera XML (the first byte
// chooses the format and the file's extension).
#include "FuzzSupport.h"
#include "camera/IntrinsicsIo.h"

#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  using F = hew::camera::IntrinsicsFormat;
  static const F kFormats[] = {F::Auto, F::OpenCv, F::RosCameraInfo, F::VispXml};
  static const char* kNames[] = {"cam.yaml", "cam.xml", "camera_info.yaml", "visp.xml"};
  const int k = data[0] % 4;
  const std::string p = hew::fuzz::writeScratch(kNames[(data[0] >> 2) % 4], data + 1, size - 1);
  (void)hew::camera::loadIntrinsics(p, kFormats[k]);
  return 0;
}
