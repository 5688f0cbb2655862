#include "core/timing_json.hpp"

#include <cmath>

#include "core/limits.hpp"
#include "core/strict_json.hpp"

namespace facsrig::core {

using nlohmann::json;

bool validEnvelopeSeconds(double s) { return std::isfinite(s) && s >= 0.0 && s <= kMaxEnvelopeSeconds; }

bool hasTimingKeys(const json& o) {
  return o.contains("onset") || o.contains("apex") || o.contains("offset") || o.contains("easing");
}

std::optional<TargetRequest::Timing> parseTiming(const json& o, const std::string& path) {
  if (!hasTimingKeys(o)) return std::nullopt;
  TargetRequest::Timing t;
  const std::string rule = std::string(kEnvelopeSecondsRule);
  if (o.contains("onset")) t.onset = boundedNumber(o["onset"], jsonPath(path, "onset"), 0.0, kMaxEnvelopeSeconds, rule);
  if (o.contains("apex")) t.apex = boundedNumber(o["apex"], jsonPath(path, "apex"), 0.0, kMaxEnvelopeSeconds, rule);
  if (o.contains("offset")) t.offset = boundedNumber(o["offset"], jsonPath(path, "offset"), 0.0, kMaxEnvelopeSeconds, rule);
  if (o.contains("easing")) {
    const json& e = o["easing"];
    auto easing = e.is_string() ? easingByName(e.get_ref<const std::string&>()) : std::nullopt;
    if (!easing) throw ParseError(jsonPath(path, "easing"), std::string(kEasingRule));
    t.easing = *easing;
  }
  return t;
}

}  // namespace facsrig::core
