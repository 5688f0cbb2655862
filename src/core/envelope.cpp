#include "core/envelope.hpp"

#include <algorithm>
#include <cmath>

namespace facsrig::core {

std::optional<Easing> easingByName(std::string_view name) {
  if (name == "linear") return Easing::Linear;
  if (name == "ease-in") return Easing::EaseIn;
  if (name == "ease-out") return Easing::EaseOut;
  if (name == "ease-in-out" || name == "smooth") return Easing::EaseInOut;
  return std::nullopt;
}

double ease(Easing e, double x) {
  x = std::clamp(x, 0.0, 1.0);
  switch (e) {
    case Easing::Linear: return x;
    case Easing::EaseIn: return x * x;
    case Easing::EaseOut: return 1.0 - (1.0 - x) * (1.0 - x);
    case Easing::EaseInOut: return x * x * (3.0 - 2.0 * x);
  }
  return x;
}

namespace {
std::uint64_t toTicks(double seconds, int tickHz) { return std::uint64_t(std::llround(seconds * tickHz)); }
}  // namespace

double Envelope::valueAtTick(std::uint64_t t, int tickHz, bool* done) const {
  if (done) *done = false;
  const std::uint64_t rise = toTicks(onset, tickHz);
  if (t < rise) return start + (peak - start) * ease(easing, double(t) / double(rise));
  if (apex < 0.0) return peak;
  const std::uint64_t fall = rise + toTicks(apex, tickHz);
  if (t < fall) return peak;
  const std::uint64_t end = fall + toTicks(offset, tickHz);
  if (t < end) return peak + (rest - peak) * ease(easing, double(t - fall) / double(end - fall));
  if (done) *done = true;
  return rest;
}

}  // namespace facsrig::core
