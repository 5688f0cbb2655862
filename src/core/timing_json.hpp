// The onset/apex/offset/easing of a timed envelope, as the API and timelines
// (JSON and CSV) give it: one parser, one set of rules and messages.
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <string_view>

#include "core/au_controller.hpp"
#include "core/limits.hpp"

namespace facsrig::core {

// Seconds of an envelope phase (kEnvelopeSecondsRule), shared by the CSV parser
// and the controller's own check.
bool validEnvelopeSeconds(double s);

// The envelope keys of an object ("onset", "apex", "offset", "easing"):
// nothing when none is present, else the timing, checked. `path` is the object's.
bool hasTimingKeys(const nlohmann::json& o);
std::optional<TargetRequest::Timing> parseTiming(const nlohmann::json& o, const std::string& path);
inline constexpr std::string_view kTimedHasNoSpeed = "a timed envelope (onset/apex/offset/easing) has no speed";
inline constexpr std::string_view kEasingRule = "must be one of linear, ease-in, ease-out, ease-in-out";

}  // namespace facsrig::core
