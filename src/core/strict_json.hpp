// Strict JSON for every external input: parsing that refuses duplicate keys
// and deep nesting and names the place of a failure, and the checks the
// parsers share (known keys, bounded numbers, the envelope timing), each
// throwing ParseError with the JSON path.
#pragma once

#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

#include "core/limits.hpp"
#include "core/parse_error.hpp"

namespace facsrig::core {

// Parses `text` as JSON. On failure returns false and sets `error` to
// "line L, column C (byte B): reason" for every kind of failure (syntax,
// invalid UTF-8, a number too large for a double, nesting deeper than
// `maxDepth`), or "/path: duplicate key \"k\"" for a key given twice.
bool parseJson(std::string_view text, nlohmann::json& out, std::string* error, int maxDepth = kMaxFileJsonDepth);

// A cheap scan before any parsing (strings skipped, nothing allocated): the
// "line L, column C (byte B): ..." error when arrays and objects nest deeper
// than `maxDepth`, empty otherwise. For parsers that recurse (tinygltf) and
// for datagrams, where a full parse of a hostile one costs milliseconds.
std::string jsonDepthError(std::string_view text, int maxDepth);

// "line L, column C (byte B)" of a byte offset.
std::string textPlace(std::string_view text, std::size_t bytePos);

// The message of any other nlohmann exception, without its "[json.exception...]" prefix.
std::string describeJsonError(const nlohmann::json::exception& e);

// Appends an RFC 6901 token to a JSON pointer ("/channels" + "AU12L").
std::string jsonPath(const std::string& parent, std::string_view token);
std::string jsonPath(const std::string& parent, std::size_t index);

// The checks, each throwing ParseError(path, reason).
// `o` must be an object whose keys are all in `allowed`:
// "/path/k: unknown key (expected a, b, c)".
void checkKeys(const nlohmann::json& o, const std::string& path, std::initializer_list<std::string_view> allowed);
// A finite JSON number (not a boolean) in [lo, hi]; else "must be <rule>".
double boundedNumber(const nlohmann::json& v, const std::string& path, double lo, double hi, std::string_view rule);

}  // namespace facsrig::core
