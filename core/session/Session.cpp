#include "session/Session.h"

namespace hew::session {

const char* sampleStateName(SampleState s) {
  switch (s) {
    case SampleState::Pending: return "pending";
    case SampleState::Detected: return "detected";
    case SampleState::Rejected: return "rejected";
    case SampleState::Excluded: return "excluded";
  }
  return "pending";
}

std::optional<SampleState> sampleStateFromName(const std::string& n) {
  if (n == "pending") return SampleState::Pending;
  if (n == "detected") return SampleState::Detected;
  if (n == "rejected") return SampleState::Rejected;
  if (n == "excluded") return SampleState::Excluded;
  return std::nullopt;
}

const Sample* Session::find(const std::string& id) const {
  for (const auto& s : samples)
    if (s.id == id) return &s;
  return nullptr;
}

size_t Session::count(SampleState st) const {
  size_t n = 0;
  for (const auto& s : samples) n += s.state == st;
  return n;
}

}  // namespace hew::session
