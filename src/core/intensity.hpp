// AU intensities: a real number 0-5 (0 absent, 1-5 = FACS A-E), or a letter.
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <variant>

namespace facsrig::core {

inline constexpr double kMaxIntensity = 5.0;

// Parses a JSON intensity: a finite number in [0, 5] or one of "A".."E"
// (A = 1 ... E = 5). On failure returns the reason ("out of range 0-5: 7").
std::variant<double, std::string> parseIntensity(const nlohmann::json& value);

// The FACS letter for an intensity, rounded to the nearest level ("" for 0).
std::string intensityLetter(double intensity);

}  // namespace facsrig::core
