// MoveIt Calibration pose samples (JSON or YAML).
#include "FuzzSupport.h"
#include "session/SessionImport.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string p = hew::fuzz::writeScratch("moveit.yaml", data, size);
  (void)hew::session::importMoveItSamples(p, hew::handeye::Setup::EyeInHand);
  return 0;
}
