// ViSP data folders: one pose_rPe_1.yaml (the input) next to a fixed image name.
#include "FuzzSupport.h"
#include "session/SessionImport.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::filesystem::path dir = [] {
    const auto d = hew::fuzz::scratchDir() / "visp";
    std::filesystem::create_directories(d);
    return d;
  }();
  std::ofstream(dir / "pose_rPe_1.yaml", std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  (void)hew::session::importVispFolder(dir.string(), (dir / "s.json").string(),
                                       hew::handeye::Setup::EyeInHand, hew::targets::TargetSpec{});
  return 0;
}
