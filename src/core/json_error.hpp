// Turning nlohmann parse failures into messages that name the place.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace facsrig {

// Parses `text` as JSON. On failure returns false and sets `error` to
// "line L, column C (byte B): reason", for every kind of failure (syntax,
// invalid UTF-8, a number too large for a double).
bool parseJson(std::string_view text, nlohmann::json& out, std::string* error);

// The message of any other nlohmann exception, without its "[json.exception...]" prefix.
std::string describeJsonError(const nlohmann::json::exception& e);

// Appends an RFC 6901 token to a JSON pointer ("/channels" + "AU12L").
std::string jsonPath(const std::string& parent, std::string_view token);

}  // namespace facsrig
