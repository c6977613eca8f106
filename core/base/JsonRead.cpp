#include "base/JsonRead.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace hew {

namespace {

std::string where(std::size_t line, std::size_t column) {
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// Depth and container sizes from the raw text (strings and escapes skipped). Malformed text
// is left to the parser, which says what is wrong.
Status scanLimits(const std::string& text, const std::string& what, const JsonLimits& limits) {
  struct Open {
    std::size_t elements = 0;
    bool empty = true;
  };
  std::vector<Open> stack;
  std::size_t line = 1, column = 0;
  bool inString = false, escaped = false;
  for (const char ch : text) {
    ++column;
    if (ch == '\n') {
      ++line;
      column = 0;
    }
    if (inString) {
      if (escaped)
        escaped = false;
      else if (ch == '\\')
        escaped = true;
      else if (ch == '"')
        inString = false;
      continue;
    }
    if (!stack.empty() && stack.back().empty && ch != ' ' && ch != '\t' && ch != '\r' &&
        ch != '\n' && ch != ']' && ch != '}') {
      stack.back().empty = false;
      stack.back().elements = 1;
    }
    switch (ch) {
      case '"':
        inString = true;
        break;
      case '[':
      case '{':
        stack.emplace_back();
        if (stack.size() > limits.maxDepth)
          return Status::invalidInput(
              what + ": JSON nested deeper than " + std::to_string(limits.maxDepth) +
              " levels at " + where(line, column) +
              ": the file is damaged or not what it should be (a session is about 8 levels deep)");
        break;
      case ']':
      case '}':
        if (!stack.empty()) stack.pop_back();
        break;
      case ',':
        if (!stack.empty() && ++stack.back().elements > limits.maxContainerSize)
          return Status::invalidInput(what + ": a JSON list or object with more than " +
                                      std::to_string(limits.maxContainerSize) + " entries at " +
                                      where(line, column) + ": split the data or check the file");
        break;
      default:
        break;
    }
  }
  return Status::ok();
}

bool findNonFinite(const nlohmann::json& j, std::string* path) {
  if (j.is_number_float()) return !std::isfinite(j.get<double>());
  if (j.is_array()) {
    for (std::size_t k = 0; k < j.size(); ++k)
      if (findNonFinite(j[k], path)) {
        *path = "[" + std::to_string(k) + "]" + *path;
        return true;
      }
  } else if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it)
      if (findNonFinite(it.value(), path)) {
        *path = "." + it.key() + *path;
        return true;
      }
  }
  return false;
}

}  // namespace

std::string jsonErrorText(const std::exception& e) {
  std::string m = e.what();
  const auto at = m.find("] ");
  if (m.rfind("[json.exception", 0) == 0 && at != std::string::npos) m.erase(0, at + 2);
  return m;
}

namespace {

int wholeNumber(const nlohmann::json& v, const std::string& name, int lo, int hi) {
  bool whole = false;
  double d = 0.0;
  if (v.is_number_unsigned()) {
    const auto u = v.get<unsigned long long>();
    whole = u <= static_cast<unsigned long long>(std::max(hi, 0));
    d = whole ? static_cast<double>(u) : 0.0;
  } else if (v.is_number_integer()) {
    d = static_cast<double>(v.get<long long>());
    whole = true;
  } else if (v.is_number_float()) {
    d = v.get<double>();
    whole = std::isfinite(d) && d == std::floor(d);
  }
  if (whole && d >= lo && d <= hi) return static_cast<int>(d);
  std::string why(1, '\'');
  why.append(name).append("' must be a whole number from ").append(std::to_string(lo));
  why.append(" to ").append(std::to_string(hi)).append(", not ").append(v.dump().substr(0, 40));
  throw nlohmann::json::type_error::create(302, why, &v);
}

}  // namespace

int jsonInt(const nlohmann::json& j, const char* key, int lo, int hi) {
  return wholeNumber(j.at(key), key, lo, hi);
}

std::vector<int> jsonInts(const nlohmann::json& j, const char* key, int lo, int hi) {
  std::vector<int> out;
  if (!j.contains(key)) return out;
  const nlohmann::json& list = j.at(key);
  if (!list.is_array())
    throw nlohmann::json::type_error::create(302, std::string("'") + key + "' must be a list",
                                             &list);
  out.reserve(list.size());
  for (size_t i = 0; i < list.size(); ++i)
    out.push_back(wholeNumber(list[i], std::string(key) + "[" + std::to_string(i) + "]", lo, hi));
  return out;
}

int jsonInt(const nlohmann::json& j, const char* key, int lo, int hi, int fallback) {
  return j.contains(key) ? jsonInt(j, key, lo, hi) : fallback;
}

Status checkJsonFinite(const nlohmann::json& j, const std::string& what) {
  std::string path;
  if (!findNonFinite(j, &path)) return Status::ok();
  if (!path.empty() && path[0] == '.') path.erase(0, 1);
  return Status::invalidInput(what + ": " + (path.empty() ? "the value" : path) +
                              " is not a finite number (an input far out of range?): not written");
}

Expected<nlohmann::json> parseJsonText(const std::string& text, const std::string& what,
                                       const JsonLimits& limits) {
  if (Status st = scanLimits(text, what, limits); !st) return st;
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    // "parse error at line 3, column 7: ..." or "number overflow parsing '1e400'".
    return Status::invalidInput(what + " is not valid JSON (" + jsonErrorText(e) +
                                "): fix the text there or restore the file");
  } catch (const std::exception& e) {
    return Status::invalidInput(what + " cannot be read as JSON: " + e.what());
  }
}

Expected<nlohmann::json> readJsonFile(const std::string& path, const std::string& what,
                                      const JsonLimits& limits) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    return Status::invalidInput(what + " is a folder, not a file: give the .json file inside it");
  if (!std::filesystem::exists(path, ec)) return Status::ioError(what + " does not exist");
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::ioError("cannot open " + what + " (check its permissions)");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) return Status::ioError("cannot read " + what);
  return parseJsonText(ss.str(), what, limits);
}

}  // namespace hew
