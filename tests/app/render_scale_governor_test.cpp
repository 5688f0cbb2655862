// --render-scale auto's policy (RenderScaleGovernor), fed frame times from a
// model of a frame's cost (a fixed part plus a part that grows with the
// pixels), so every case is repeatable: it steps down until frames keep to
// the rate, comes back up when there is time to spare, never below its
// floor, does not swing between two levels, and takes no harm from a broken clock.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "app/render_scale_governor.hpp"

namespace facsrig::app {
namespace {

constexpr double kBudget = 1.0 / 60.0;

// A frame at `scale`: `fixed` seconds whatever the size, `pixels` at full
// size, `swap` after the work; vsync holds the period to at least one refresh.
struct CostModel {
  double fixed, pixels, swap = 0.001;
  bool vsync = false;
  double refresh = kBudget;  // seconds per refresh under vsync
  double work(float s) const { return fixed + pixels * double(s) * double(s); }
  double period(float s) const { return std::max(work(s) + swap, vsync ? refresh : 0.0); }
};

// Runs `frames` frames; returns how often the scale changed in the last `tail`.
int run(RenderScaleGovernor& g, const CostModel& m, int frames, int tail = 0) {
  int changes = 0;
  float s = g.scale();
  for (int i = 0; i < frames; ++i) {
    const float next = g.frame(m.period(s), m.work(s));
    if (next != s && i >= frames - tail) ++changes;
    s = next;
  }
  return changes;
}

bool onGrid(float s) {
  const float steps = s / RenderScaleGovernor::kStep;
  return std::abs(steps - std::round(steps)) < 1e-4f;
}

TEST(RenderScaleGovernor, StartsAtFullSizeAndStaysThereWhenFramesKeepToTheRate) {
  RenderScaleGovernor g;
  EXPECT_EQ(g.scale(), 1.0f);
  EXPECT_EQ(run(g, {0.004, 0.008}, 1000, 1000), 0);
  EXPECT_EQ(g.scale(), 1.0f);
}

TEST(RenderScaleGovernor, StepsDownUntilFramesKeepToTheRateAndSettles) {
  RenderScaleGovernor g;
  const CostModel slow{0.006, 0.020};  // 27 ms at full size: 37 fps
  run(g, slow, 2000);
  const float s = g.scale();
  EXPECT_LT(s, 1.0f);
  EXPECT_GE(s, 0.5f);
  EXPECT_TRUE(onGrid(s)) << s;
  EXPECT_LE(slow.period(s), kBudget * 1.05) << "settled at " << s;
  // As large as fits: one step up would need more than the budget's 80 %.
  const float up = s + RenderScaleGovernor::kStep;
  EXPECT_GE(slow.work(up), 0.8 * kBudget) << "settled at " << s;
  EXPECT_EQ(run(g, slow, 3000, 3000), 0) << "it swung";
}

// 27 ms at full size, 26 of them work: the pixel model puts the fit at
// 0.73, so the first decision goes most of the way (0.70), not one step.
TEST(RenderScaleGovernor, TheFirstStepDownGoesMostOfTheWayAtOnce) {
  RenderScaleGovernor g;
  const CostModel slow{0.006, 0.020};
  run(g, slow, RenderScaleGovernor::kWindow);
  EXPECT_GE(g.scale(), 0.65f);
  EXPECT_LE(g.scale(), 0.75f);
}

// The work fits (13 of 16.7 ms) but a 6 ms swap makes the period 19 ms:
// what the viewer sees decides.
TEST(RenderScaleGovernor, StepsDownWhenTheSwapPushesThePeriodOver) {
  RenderScaleGovernor g;
  CostModel m{0.004, 0.009};
  m.swap = 0.006;
  run(g, m, 200);
  EXPECT_LT(g.scale(), 1.0f);
  EXPECT_LE(m.period(g.scale()), kBudget * 1.05);
}

// Under vsync at 50 Hz every period is 20 ms, over a 60 fps budget, but the
// work is short: fewer pixels would not help, so the scale stays.
TEST(RenderScaleGovernor, ADisplaySlowerThanTheTargetDoesNotLowerCheapFrames) {
  RenderScaleGovernor g;
  CostModel m{0.002, 0.003};
  m.vsync = true;
  m.refresh = 0.020;
  EXPECT_EQ(run(g, m, 2000, 2000), 0);
  EXPECT_EQ(g.scale(), 1.0f);
  // Aimed at the display's own rate, frames that fit it keep full size too.
  RenderScaleGovernor fifty(50.0);
  CostModel heavier{0.006, 0.010};
  heavier.vsync = true;
  heavier.refresh = 0.020;
  EXPECT_EQ(run(fifty, heavier, 2000, 2000), 0);
  EXPECT_EQ(fifty.scale(), 1.0f);
}

TEST(RenderScaleGovernor, ComesBackUpWhenTheFramesGetCheaper) {
  RenderScaleGovernor g;
  run(g, {0.006, 0.020}, 2000);
  ASSERT_LT(g.scale(), 1.0f);
  run(g, {0.003, 0.007}, 4000);
  EXPECT_EQ(g.scale(), 1.0f);
}

TEST(RenderScaleGovernor, UnderVsyncSpareTimeStillRaisesTheScale) {
  RenderScaleGovernor g;
  run(g, {0.006, 0.020}, 2000);
  ASSERT_LT(g.scale(), 1.0f);
  // Every period is one refresh, so only the work shows the time to spare.
  CostModel cheap{0.003, 0.007};
  cheap.vsync = true;
  run(g, cheap, 4000);
  EXPECT_EQ(g.scale(), 1.0f);
}

TEST(RenderScaleGovernor, NeverGoesBelowItsFloor) {
  RenderScaleGovernor g(60.0, 0.5f);
  run(g, {0.080, 0.100}, 2000);
  EXPECT_FLOAT_EQ(g.scale(), 0.5f);
  RenderScaleGovernor lower(60.0, 0.3f, 0.9f);
  EXPECT_FLOAT_EQ(lower.scale(), 0.9f);
  run(lower, {0.080, 0.100}, 2000);
  EXPECT_FLOAT_EQ(lower.scale(), 0.3f);
}

// A swap too costly for the step up's margin (the work at the next level
// fits, the period does not): each probe up fails, and the hold on the
// level that ran over doubles each time, so after the first seconds the
// scale changes a few times a minute, not every few seconds.
TEST(RenderScaleGovernor, DoesNotSwingBetweenTwoLevels) {
  RenderScaleGovernor g;
  CostModel m{0.004, 0.016};
  m.swap = 0.006;
  run(g, m, 600);
  EXPECT_LE(run(g, m, 3600, 3600), 4);
  EXPECT_LE(run(g, m, 3600, 3600), 2);
  EXPECT_LE(m.period(g.scale()), kBudget * 1.05);
}

TEST(RenderScaleGovernor, ABrokenClockDoesNotBreakIt) {
  RenderScaleGovernor g;
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 400; ++i) {
    const double v[] = {nan, inf, -inf, -1.0, 1e300, 0.0};
    const float s = g.frame(v[i % 6], v[(i / 6) % 6]);
    EXPECT_GE(s, 0.5f);
    EXPECT_LE(s, 1.0f);
  }
  RenderScaleGovernor odd(nan, nan, nan);
  EXPECT_GE(odd.frame(0.1, 0.1), RenderScaleGovernor::kStep);
  EXPECT_LE(odd.scale(), 1.0f);
}

}  // namespace
}  // namespace facsrig::app
