// Per-control transforms from a normalised control value to a 0..1 drive:
// half selection (split axes), invert, dead zone, range, response curve,
// latch/hold and smoothing. Stateless parts are free functions; the state
// (smoothing, hold) lives in ShapingState so one Shaping serves many devices.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

namespace facsrig::input {

// A response curve on 0..1: a gamma (x^gamma) or points joined by straight lines.
struct Curve {
  double gamma = 1.0;
  std::vector<std::pair<double, double>> points;  // sorted by x, covering 0..1
  double apply(double x) const;
};

enum class Half : std::uint8_t { Full, Negative, Positive };

struct Shaping {
  Half half = Half::Full;  // which direction of a bipolar axis drives this
  bool invert = false;
  double deadzone = 0.0;   // of the magnitude; the rest is rescaled so there is no step
  double rangeLo = 0.0, rangeHi = 1.0;  // input travel that maps to 0..1
  Curve curve;
  double smoothing = 0.0;  // time constant in seconds; 0 = none
  bool latch = false;      // each press toggles on/off (buttons)
  bool hold = false;       // keeps the highest value reached until the control next leaves rest
};

struct ShapingState {
  double smoothed = 0.0;
  double peak = 0.0;
  bool away = false;  // hold: the control is away from rest
  void clear() { *this = {}; }
};

// The stateless part: value (-1..1 or 0..1; `bipolar` says which) to 0..1.
double shapeValue(const Shaping& s, double value, bool bipolar);
// Hold and smoothing, once per tick at `tickHz`.
double shapeTick(const Shaping& s, ShapingState& st, double shaped, int tickHz);

}  // namespace facsrig::input
