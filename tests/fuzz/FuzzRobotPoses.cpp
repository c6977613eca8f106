// readRobotPoses under each vendor preset (the first byte chooses it) and the plain format.
#include "FuzzSupport.h"
#include "session/RobotPoseFormat.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  static const char* kPresets[] = {"ur", "kuka", "fanuc", "abb", "franka", ""};
  const char* name = kPresets[data[0] % 6];
  hew::session::RobotPoseFormat f;
  if (*name) {
    auto p = hew::session::RobotPoseFormat::preset(name);
    if (!p) __builtin_trap();
    f = *p;
  }
  const std::string path = hew::fuzz::writeScratch("robot.csv", data + 1, size - 1);
  (void)hew::session::readRobotPoses(path, f);
  return 0;
}
