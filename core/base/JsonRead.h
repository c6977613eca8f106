#pragma once
// The one way core/, app/ and the GUI read JSON text: the nesting depth and the length of every
// array and object are checked by a scan of the raw text *before* nlohmann builds (and later
// copies, recursively) its tree, so a hostile file (10^6 nested arrays) is refused with its
// line and column instead of overflowing the stack. Errors name `what` (usually the file).

#include "base/Status.h"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <exception>
#include <string>
#include <vector>

namespace hew {

struct JsonLimits {
  std::size_t maxDepth = 64;                 // sessions are about 8 levels deep
  std::size_t maxContainerSize = 5'000'000;  // elements of one array / members of one object
};

// Parses `text`; `what` names it in messages ("session file 'a/session.json'").
Expected<nlohmann::json> parseJsonText(const std::string& text, const std::string& what,
                                       const JsonLimits& limits = {});
// Reads and parses a file: refuses folders and unreadable files with the path in the message.
Expected<nlohmann::json> readJsonFile(const std::string& path, const std::string& what,
                                      const JsonLimits& limits = {});

// nlohmann's "[json.exception.type_error.302] type must be number, but is string" without the
// bracketed prefix, for messages that name the file and field themselves.
std::string jsonErrorText(const std::exception& e);

// The whole number at j[key], refused (nlohmann::json::type_error 302, naming the key and the
// range) unless it is one within [lo, hi]: a float or an out-of-range number read with
// get<int>() is undefined behaviour (a fuzzed session had "rows": 9.6e83). 3.0 is accepted as 3.
// Without `fallback` the key is required (json::out_of_range 403 when absent).
int jsonInt(const nlohmann::json& j, const char* key, int lo, int hi);
int jsonInt(const nlohmann::json& j, const char* key, int lo, int hi, int fallback);
// The list of whole numbers at j[key] (empty when absent), each checked as jsonInt checks one.
std::vector<int> jsonInts(const nlohmann::json& j, const char* key, int lo, int hi);

// Every JSON the program writes goes through this check: JSON has no NaN or infinity (nlohmann
// would write null), and a non-finite result is refused, never rewritten as 0. The message
// names the first such field ("results[0].residuals.translation_m_mean").
Status checkJsonFinite(const nlohmann::json& j, const std::string& what);

}  // namespace hew
