#include "core/intensity.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/parse_error.hpp"

namespace facsrig::core {

std::variant<double, std::string> parseIntensity(const nlohmann::json& value) {
  if (value.is_string()) {
    const auto& s = value.get_ref<const std::string&>();
    if (s.size() == 1 && s[0] >= 'A' && s[0] <= 'E') return double(s[0] - 'A' + 1);
    if (s.size() == 1 && s[0] >= 'a' && s[0] <= 'e') return double(s[0] - 'a' + 1);
    return "intensity must be a number 0-5 or a letter A-E, got " + quotedText(s, 16);
  }
  if (value.is_boolean() || !value.is_number())
    return std::string("intensity must be a number 0-5 or a letter A-E, got ") +
           value.type_name();
  const double v = value.get<double>();
  if (!std::isfinite(v)) return std::string("intensity is not finite");
  if (v < 0.0 || v > kMaxIntensity)
    return "intensity out of range 0-5: " + value.dump();
  return v + 0.0;  // -0 is stored (and echoed) as 0
}

std::string intensityLetter(double intensity) {
  const long level = std::lround(intensity);
  if (level <= 0) return "";
  return std::string(1, static_cast<char>('A' + std::min(level, 5L) - 1));
}

}  // namespace facsrig::core
