#include "json_error.hpp"

#include <algorithm>

namespace facsrig {

namespace {
std::string placeOf(std::string_view text, std::size_t bytePos) {
  const std::size_t byte = std::min<std::size_t>(bytePos, text.size());
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i + 1 < byte; ++i) {
    if (text[i] == '\n') { ++line; column = 1; } else { ++column; }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column) + " (byte " + std::to_string(bytePos) + ")";
}

// The DOM builder, but keeping the position of a failure: nlohmann reports
// positions for syntax errors only, not for overflowing numbers.
class PositionedDomParser : public nlohmann::detail::json_sax_dom_parser<nlohmann::json> {
 public:
  explicit PositionedDomParser(nlohmann::json& j) : json_sax_dom_parser(j, false) {}
  template <class Exception>
  bool parse_error(std::size_t position, const std::string&, const Exception& ex) {
    position_ = position;
    message_ = describeJsonError(ex);
    return false;
  }
  std::size_t position_ = 0;
  std::string message_;
};
}  // namespace

bool parseJson(std::string_view text, nlohmann::json& out, std::string* error) {
  out = nlohmann::json();
  // nlohmann stops at a NUL byte as if the input ended there; refuse it instead.
  if (auto nul = text.find('\0'); nul != std::string_view::npos) {
    if (error) *error = placeOf(text, nul + 1) + ": NUL byte in JSON text";
    return false;
  }
  PositionedDomParser sax(out);
  const bool ok = nlohmann::json::sax_parse(text.begin(), text.end(), &sax);
  if (ok) return true;
  if (error) {
    std::string m = sax.message_;
    // Drop nlohmann's own "parse error at line 1, column 2: " since we give the place.
    if (auto p = m.find(": "); m.rfind("parse error", 0) == 0 && p != std::string::npos) m = m.substr(p + 2);
    *error = placeOf(text, sax.position_) + ": " + m;
  }
  out = nlohmann::json();
  return false;
}

std::string describeJsonError(const nlohmann::json::exception& e) {
  std::string what = e.what();
  if (what.rfind("[json.exception", 0) == 0)
    if (auto p = what.find("] "); p != std::string::npos) what = what.substr(p + 2);
  return what;
}

std::string jsonPath(const std::string& parent, std::string_view token) {
  std::string out = parent + "/";
  for (char c : token) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

}  // namespace facsrig
