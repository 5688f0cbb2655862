// Approach dynamics with OpenFACS speed semantics.
//
// OpenFACS moves the current value a fraction `speed` of the remaining
// distance each rendered frame (60 fps). We define speed per 1/60 s of
// simulated time and convert it to the tick rate, so the motion over time is
// the same at any --tick-hz: after t seconds the remaining distance is
// (1 - speed)^(60 t).
#pragma once

#include <algorithm>
#include <cmath>

namespace facsrig::core {

inline constexpr double kSpeedReferenceHz = 60.0;

// Fraction of the remaining distance covered in one tick at tickHz.
inline double perTickFraction(double speed, double tickHz) {
  speed = std::clamp(speed, 0.0, 1.0);
  if (speed >= 1.0) return 1.0;
  return 1.0 - std::pow(1.0 - speed, kSpeedReferenceHz / tickHz);
}

// One tick of the approach; snaps when within a negligible distance so the
// value reaches its target exactly instead of creeping forever.
inline double approach(double current, double target, double fraction) {
  const double next = current + (target - current) * fraction;
  return std::abs(target - next) < 1e-9 ? target : next;
}

}  // namespace facsrig::core
