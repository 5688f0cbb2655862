#include "input/shaping.hpp"

#include <algorithm>
#include <cmath>

namespace facsrig::input {

double Curve::apply(double x) const {
  x = std::clamp(x, 0.0, 1.0);
  if (!points.empty()) {
    if (x <= points.front().first) return points.front().second;
    for (std::size_t i = 1; i < points.size(); ++i) {
      const auto [x0, y0] = points[i - 1];
      const auto [x1, y1] = points[i];
      if (x <= x1) return x1 == x0 ? y1 : y0 + (y1 - y0) * (x - x0) / (x1 - x0);
    }
    return points.back().second;
  }
  return gamma == 1.0 ? x : std::pow(x, gamma);
}

double shapeValue(const Shaping& s, double value, bool bipolar) {
  if (!std::isfinite(value)) return 0.0;
  double v = value;
  if (s.invert) v = bipolar ? -v : 1.0 - v;
  double m;
  if (!bipolar) m = std::clamp(v, 0.0, 1.0);
  else if (s.half == Half::Negative) m = std::clamp(-v, 0.0, 1.0);
  else if (s.half == Half::Positive) m = std::clamp(v, 0.0, 1.0);
  else m = (std::clamp(v, -1.0, 1.0) + 1.0) * 0.5;  // a whole axis: -1..1 -> 0..1
  if (s.deadzone > 0.0) m = m <= s.deadzone ? 0.0 : (m - s.deadzone) / (1.0 - s.deadzone);
  if (s.rangeLo != 0.0 || s.rangeHi != 1.0) m = std::clamp((m - s.rangeLo) / (s.rangeHi - s.rangeLo), 0.0, 1.0);
  return s.curve.apply(m);
}

double shapeTick(const Shaping& s, ShapingState& st, double shaped, int tickHz) {
  double v = shaped;
  if (s.hold) {
    if (v > 0.0) {
      st.peak = st.away ? std::max(st.peak, v) : v;
      st.away = true;
    } else {
      st.away = false;
    }
    v = st.peak;
  }
  if (s.smoothing > 0.0) {
    const double a = 1.0 - std::exp(-1.0 / (s.smoothing * tickHz));
    st.smoothed += a * (v - st.smoothed);
    if (std::abs(st.smoothed - v) < 1e-4) st.smoothed = v;  // settle exactly, so the target stops changing
    v = st.smoothed;
  }
  return v;
}

}  // namespace facsrig::input
