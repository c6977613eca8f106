// easy_handeye's calibration (ROS 1 and ROS 2) and easy_handeye2's samples files.
#include "FuzzSupport.h"
#include "session/EasyHandEye.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string p = hew::fuzz::writeScratch("easy_handeye.yaml", data, size);
  (void)hew::session::readEasyHandEyeCalibration(p);
  (void)hew::session::importEasyHandEyeSamples(p);
  return 0;
}
