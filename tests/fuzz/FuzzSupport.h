#pragma once
// Helpers for the libFuzzer harnesses: the readers take paths, so each input is written to a
// file of this process's own under $TMPDIR (tmpfs in CI) first.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace hew::fuzz {

inline std::filesystem::path scratchDir() {
  static const std::filesystem::path d = [] {
    const char* t = std::getenv("TMPDIR");
    std::filesystem::path p =
        std::filesystem::path(t && *t ? t : "/tmp") / ("hew-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(p);
    return p;
  }();
  return d;
}

inline std::string writeScratch(const std::string& name, const uint8_t* data, size_t size) {
  const std::filesystem::path p = scratchDir() / name;
  std::ofstream(p, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return p.string();
}

}  // namespace hew::fuzz
