#include "core/strict_json.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_set>
#include <vector>

namespace facsrig::core {

using nlohmann::json;

std::string textPlace(std::string_view text, std::size_t bytePos) {
  const std::size_t byte = std::min<std::size_t>(bytePos, text.size());
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i + 1 < byte; ++i) {
    if (text[i] == '\n') { ++line; column = 1; } else { ++column; }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column) + " (byte " + std::to_string(bytePos) + ")";
}

std::string jsonDepthError(std::string_view text, int maxDepth) {
  int depth = 0;
  bool inString = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inString) {
      if (c == '\\') ++i;
      else if (c == '"') inString = false;
      continue;
    }
    if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      if (++depth > maxDepth)
        return textPlace(text, i + 1) + ": nested deeper than " + std::to_string(maxDepth) + " levels";
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return {};
}

namespace {

// The DOM builder, but keeping the position of a failure (nlohmann reports
// positions for syntax errors only, not for overflowing numbers) and refusing
// a key given twice (nlohmann keeps the last one silently).
class StrictDomParser : public nlohmann::detail::json_sax_dom_parser<json> {
 public:
  using Base = nlohmann::detail::json_sax_dom_parser<json>;
  explicit StrictDomParser(json& j) : Base(j, false) {}

  bool null() { return value() && Base::null(); }
  bool boolean(bool v) { return value() && Base::boolean(v); }
  bool number_integer(number_integer_t v) { return value() && Base::number_integer(v); }
  bool number_unsigned(number_unsigned_t v) { return value() && Base::number_unsigned(v); }
  bool number_float(number_float_t v, const string_t& s) { return value() && Base::number_float(v, s); }
  bool string(string_t& v) { return value() && Base::string(v); }
  bool binary(binary_t& v) { return value() && Base::binary(v); }
  bool start_object(std::size_t n) {
    if (!value()) return false;
    frames_.push_back({true, {}, {}, 0});
    return Base::start_object(n);
  }
  bool start_array(std::size_t n) {
    if (!value()) return false;
    frames_.push_back({false, {}, {}, 0});
    return Base::start_array(n);
  }
  bool end_object() {
    frames_.pop_back();
    return Base::end_object();
  }
  bool end_array() {
    frames_.pop_back();
    return Base::end_array();
  }
  bool key(string_t& k) {
    Frame& f = frames_.back();
    f.key = k;
    if (!f.keys.insert(k).second) {
      duplicate_ = printable(path()) + ": duplicate key " + quotedText(k);  // keys on the path may hold control characters
      return false;
    }
    return Base::key(k);
  }
  template <class Exception>
  bool parse_error(std::size_t position, const std::string&, const Exception& ex) {
    position_ = position;
    message_ = describeJsonError(ex);
    return false;
  }

  std::size_t position_ = 0;
  std::string message_, duplicate_;

 private:
  struct Frame {
    bool object;
    std::unordered_set<std::string> keys;
    std::string key;
    std::size_t count;  // array elements begun
  };
  bool value() {
    if (!frames_.empty() && !frames_.back().object) ++frames_.back().count;
    return true;
  }
  std::string path() const {
    std::string p;
    for (const Frame& f : frames_) p = f.object ? jsonPath(p, f.key) : jsonPath(p, f.count - 1);
    return p.empty() ? "/" : p;
  }
  std::vector<Frame> frames_;
};

}  // namespace

bool parseJson(std::string_view text, json& out, std::string* error, int maxDepth) {
  out = json();
  std::string problem;
  // nlohmann stops at a NUL byte as if the input ended there; refuse it instead.
  if (auto nul = text.find('\0'); nul != std::string_view::npos) problem = textPlace(text, nul + 1) + ": NUL byte in JSON text";
  if (problem.empty()) problem = jsonDepthError(text, maxDepth);
  if (problem.empty()) {
    StrictDomParser sax(out);
    if (json::sax_parse(text.begin(), text.end(), &sax)) return true;
    if (!sax.duplicate_.empty()) {
      problem = sax.duplicate_;
    } else {
      std::string m = sax.message_;
      // Drop nlohmann's own "parse error at line 1, column 2: " since we give the place.
      if (auto p = m.find(": "); m.rfind("parse error", 0) == 0 && p != std::string::npos) m = m.substr(p + 2);
      problem = textPlace(text, sax.position_) + ": " + printable(m, 200);
    }
  }
  if (error) *error = std::move(problem);
  out = json();
  return false;
}

std::string describeJsonError(const json::exception& e) {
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

std::string jsonPath(const std::string& parent, std::size_t index) { return parent + "/" + std::to_string(index); }

void checkKeys(const json& o, const std::string& path, std::initializer_list<std::string_view> allowed) {
  if (!o.is_object()) throw ParseError(path, std::string("must be an object, got ") + o.type_name());
  for (const auto& item : o.items()) {
    const std::string& k = item.key();
    if (std::find(allowed.begin(), allowed.end(), k) != allowed.end()) continue;
    std::string list;
    for (auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
    throw ParseError(jsonPath(path, printable(k, 40)), "unknown key (expected " + list + ")");
  }
}

double boundedNumber(const json& v, const std::string& path, double lo, double hi, std::string_view rule) {
  const bool number = v.is_number() && !v.is_boolean();
  const double d = number ? v.get<double>() : 0.0;
  if (!number || !std::isfinite(d) || d < lo || d > hi) throw ParseError(path, "must be " + std::string(rule));
  return d + 0.0;  // -0 is 0
}

}  // namespace facsrig::core
