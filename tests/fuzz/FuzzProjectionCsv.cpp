// readProjectionCsv: id,m11..m34 projection-matrix files.
#include "FuzzSupport.h"
#include "session/PoseCsv.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string p = hew::fuzz::writeScratch("projections.csv", data, size);
  (void)hew::session::readProjectionCsv(p);
  return 0;
}
