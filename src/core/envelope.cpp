#include "envelope.hpp"

#include <algorithm>

namespace facsrig {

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

double Envelope::valueAt(double s, bool* done) const {
  if (done) *done = false;
  if (s < onset) return start + (peak - start) * ease(easing, s / onset);
  s -= onset;
  if (apex < 0.0 || s < apex) return peak;
  s -= apex;
  if (s < offset) return peak + (rest - peak) * ease(easing, s / offset);
  if (done) *done = true;
  return rest;
}

}  // namespace facsrig
