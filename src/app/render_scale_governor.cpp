#include "app/render_scale_governor.hpp"

#include <algorithm>
#include <cmath>

namespace facsrig::app {

namespace {

double median(std::array<double, RenderScaleGovernor::kWindow> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

}  // namespace

namespace {

constexpr int kFullLevel = 20;  // 1 / kStep
static_assert(RenderScaleGovernor::kStep * kFullLevel == 1.0f);

// A scale as a level of the grid, rounded up or down, within [1, kFullLevel].
int levelOf(float scale, float fallback, bool up) {
  const float s = std::isfinite(scale) ? std::clamp(scale, 0.0f, 1.0f) : fallback;
  const float steps = s / RenderScaleGovernor::kStep;
  return std::clamp(int(up ? std::ceil(steps - 1e-3f) : std::floor(steps + 1e-3f)), 1, kFullLevel);
}

}  // namespace

RenderScaleGovernor::RenderScaleGovernor(double targetFps, float minScale, float maxScale)
    : budget_(1.0 / (std::isfinite(targetFps) ? std::clamp(targetFps, 1.0, 1000.0) : 60.0)),
      min_(levelOf(minScale, 0.5f, true)),
      max_(std::max(min_, levelOf(maxScale, 1.0f, false))),
      level_(max_) {}

float RenderScaleGovernor::frame(double periodSeconds, double workSeconds) {
  // A hostile clock (a suspended laptop, a debugger) must not push the scale around for good.
  periods_[std::size_t(count_)] = std::isfinite(periodSeconds) ? std::clamp(periodSeconds, 0.0, 10.0) : 0.0;
  works_[std::size_t(count_)] = std::isfinite(workSeconds) ? std::clamp(workSeconds, 0.0, 10.0) : 0.0;
  if (++count_ == kWindow) {
    count_ = 0;
    decide(median(periods_), median(works_));
  }
  return scale();
}

// Down on the period, which is what the viewer sees; up on the work, since
// under vsync a frame with time to spare still takes a whole period. A
// frame's cost is taken as growing with its pixels (the square of the
// scale): that overstates what a step saves (vertices and binning stay), so
// a step down may take a few decisions, and a step up is taken only with a
// fifth of the budget spare for the swap. The level that ran over stays out
// of reach for a while, so the scale does not swing between two levels.
void RenderScaleGovernor::decide(double period, double work) {
  if (hold_ > 0 && --hold_ == 0) ceiling_ = 1 << 20;
  if (period > budget_ * 1.05) {
    if (level_ <= min_) return;
    const double fit = double(level_) * std::sqrt(0.9 * budget_ / period);
    ceiling_ = level_;
    hold_ = kHoldDecisions;
    level_ = std::clamp(int(std::floor(fit + 1e-6)), min_, level_ - 1);
    return;
  }
  const int up = level_ + 1;
  if (up > max_ || up >= ceiling_) return;
  const double grow = double(up) * double(up) / (double(level_) * double(level_));
  if (work * grow < 0.8 * budget_) level_ = up;
}

}  // namespace facsrig::app
