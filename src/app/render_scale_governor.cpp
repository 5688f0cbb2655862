#include "app/render_scale_governor.hpp"

#include <algorithm>
#include <cmath>

namespace facsrig::app {

namespace {

double median(std::array<double, RenderScaleGovernor::kWindow> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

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

// Down when the period, what the viewer sees, is over the budget and the
// work, what the scale changes, is a large part of it: under a display
// slower than the target (vsync at 50 Hz) the period is long while the work
// is short, and drawing fewer pixels would not help. The level down is the
// nearest to the one whose work would fit beside the rest of the period
// (swap, waits), taking a frame's work as growing with its pixels (the
// square of the scale); that overstates what a step saves (vertices and
// binning stay), so coming down may take a few decisions. Up one step on
// the work alone, since under vsync spare time does not show in the
// period, when it would leave a fifth of the budget. The level that ran
// over stays out of reach for a hold, doubled each time a step back up runs
// over again, so a swap too costly for the margin does not swing the
// picture between two sharpnesses.
void RenderScaleGovernor::decide(double period, double work) {
  if (hold_ > 0 && --hold_ == 0) ceiling_ = 1 << 20;
  if (sinceChange_ < kMaxHoldDecisions * 4) ++sinceChange_;
  if (period > budget_ * 1.05 && work > budget_ * 0.6) {
    if (level_ <= min_) return;
    const double room = (0.95 * budget_ - (period - work)) / work;
    const double fit = room > 0.0 ? double(level_) * std::sqrt(room) : 0.0;
    // A probe that failed soon after it was made: hold longer.
    const bool probeFailed = lastStepUp_ && sinceChange_ <= kHoldDecisions;
    holdLength_ = probeFailed ? std::min(holdLength_ * 2, kMaxHoldDecisions) : kHoldDecisions;
    lastStepUp_ = false;
    sinceChange_ = 0;
    ceiling_ = level_;
    hold_ = holdLength_;
    level_ = std::clamp(int(std::lround(fit)), min_, level_ - 1);
    return;
  }
  const int up = level_ + 1;
  if (up > max_ || up >= ceiling_) return;
  const double grow = double(up) * double(up) / (double(level_) * double(level_));
  if (work * grow < 0.8 * budget_) {
    level_ = up;
    lastStepUp_ = true;
    sinceChange_ = 0;
  }
}

}  // namespace facsrig::app
