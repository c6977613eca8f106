#include "base/NumberParse.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace hew {

namespace {
bool blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

// `text` without leading and trailing blanks.
std::string trimmed(const std::string& text) {
  std::size_t b = 0, e = text.size();
  while (b < e && blank(text[b])) ++b;
  while (e > b && blank(text[e - 1])) --e;
  return text.substr(b, e - b);
}
}  // namespace

bool parseFiniteNumber(const std::string& text, double* out) {
  const std::string s = trimmed(text);
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size()) return false;
  if (errno == ERANGE && std::abs(v) == HUGE_VAL) return false;  // overflow; underflow is fine
  if (!std::isfinite(v)) return false;
  *out = v;
  return true;
}

bool parseWholeNumber(const std::string& text, long long lo, long long hi, long long* out) {
  const std::string s = trimmed(text);
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (end != s.c_str() + s.size() || errno == ERANGE || v < lo || v > hi) return false;
  *out = v;
  return true;
}

}  // namespace hew
