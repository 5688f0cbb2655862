// Timed envelopes (onset, apex, offset): the target rises from where the
// channel is to a peak over `onset` seconds, holds for `apex` seconds (for
// ever when apex < 0) and returns to rest over `offset` seconds.
//
// Phase boundaries fall on ticks: each duration is rounded to the nearest
// whole tick (round(seconds * tickHz)), the same rule timelines use, so the
// apex is reached exactly at tick round(onset * tickHz) after the start and
// accumulated floating-point error never shifts a phase by a tick.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace facsrig::core {

enum class Easing : std::uint8_t { Linear, EaseIn, EaseOut, EaseInOut };
std::optional<Easing> easingByName(std::string_view name);  // "linear", "ease-in", ...
double ease(Easing e, double x);  // x in [0, 1] -> [0, 1]

struct Envelope {
  double start = 0.0;     // value when the envelope began
  double peak = 0.0;      // apex value
  double rest = 0.0;      // value after the offset
  double onset = 0.0;     // s
  double apex = -1.0;     // s; < 0 holds the apex until replaced
  double offset = 0.0;    // s
  Easing easing = Easing::Linear;
  std::uint64_t startTick = 0;

  // The value `elapsed` ticks after the start at `tickHz`; `done` once the
  // offset has finished.
  double valueAtTick(std::uint64_t elapsed, int tickHz, bool* done) const;
};

}  // namespace facsrig::core
