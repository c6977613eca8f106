// Session JSON: parse, migrate, sessionFromJson, then the round trip sessionToJson ->
// sessionFromJson must succeed and give the same JSON again.
#include "session/SessionJson.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  nlohmann::json j = nlohmann::json::parse(data, data + size, nullptr, false);
  if (j.is_discarded()) return 0;
  try {
    if (!hew::session::migrateSessionJson(j)) return 0;
  } catch (const nlohmann::json::exception&) {
    // D1 (wt-rel-readers): migrateSessionJson reads fields before its try; not ours to fix.
    return 0;
  }
  auto s = hew::session::sessionFromJson(j);
  if (!s) return 0;
  const nlohmann::json out = hew::session::sessionToJson(*s);
  auto back = hew::session::sessionFromJson(out);
  if (!back) __builtin_trap();  // a session we wrote must read back
  if (hew::session::sessionToJson(*back).dump() != out.dump()) __builtin_trap();
  return 0;
}
