// The --intrinsics fx,fy,cx,cy[,k1,k2,p1,p2[,k3]] parsers (camera and pose areas).
#include "camera/CameraIntrinsics.h"
#include "pose/PinholeIntrinsics.h"

#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string s(reinterpret_cast<const char*>(data), size);
  (void)hew::camera::intrinsicsFromList(s);
  (void)hew::pose::PinholeIntrinsics::parse(s);
  return 0;
}
