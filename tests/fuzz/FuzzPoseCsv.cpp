// readPoseCsv: the solve command's id,tx,ty,tz,qx,qy,qz,qw files.
#include "FuzzSupport.h"
#include "session/PoseCsv.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string p = hew::fuzz::writeScratch("poses.csv", data, size);
  (void)hew::session::readPoseCsv(p, "robot poses (base_from_gripper)");
  return 0;
}
