// loadIntrinsics: OpenCV YAML/XML, ROS camera_info YAML and ViSP camera XML (the first byte
// chooses the format and the file's extension).
#include "FuzzSupport.h"
#include "camera/IntrinsicsIo.h"

#include <cctype>
#include <string>

namespace {

// Temporary, until core/camera/IntrinsicsIo.cpp (readers branch) checks matrix sizes: an
// OpenCV matrix whose rows/cols is not a 1-2 digit number makes FileStorage allocate
// gigabytes (tests/fuzz/regressions/README.md); such inputs are skipped so that the CI smoke
// run finds new bugs instead of this known one.
bool knownHugeMatrix(const std::string& s) {
  for (const char* key : {"rows", "cols"}) {
    for (size_t at = s.find(key); at != std::string::npos; at = s.find(key, at + 1)) {
      size_t i = at + 4;
      while (i < s.size() && (s[i] == ':' || s[i] == ' ' || s[i] == '>' || s[i] == '"')) ++i;
      size_t digits = 0;
      while (i + digits < s.size() && std::isdigit(static_cast<unsigned char>(s[i + digits])))
        ++digits;
      if (digits == 0 || digits > 2) return true;
    }
  }
  return false;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  if (knownHugeMatrix(std::string(reinterpret_cast<const char*>(data), size))) return 0;
  using F = hew::camera::IntrinsicsFormat;
  static const F kFormats[] = {F::Auto, F::OpenCv, F::RosCameraInfo, F::VispXml};
  static const char* kNames[] = {"cam.yaml", "cam.xml", "camera_info.yaml", "visp.xml"};
  const int k = data[0] % 4;
  const std::string p = hew::fuzz::writeScratch(kNames[(data[0] >> 2) % 4], data + 1, size - 1);
  (void)hew::camera::loadIntrinsics(p, kFormats[k]);
  return 0;
}
