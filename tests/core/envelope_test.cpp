#include "core/envelope.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/au_controller.hpp"

using namespace facsrig;
using namespace facsrig::core;

TEST(Envelope, ReachesApexAtTheRightTick) {
  AuController c(ControllerConfig{60, 1, 0.1});
  c.idle().setAllEnabled(false);
  const ChannelId au12 = *channelByName("AU12L");
  TargetRequest r{{{au12, 4.0}}, std::nullopt, true, kApiSource, TargetRequest::Timing{0.5, 1.0, 0.25, Easing::Linear}};
  ASSERT_TRUE(c.apply(r));
  std::vector<double> v;
  for (int i = 0; i < 120; ++i) {
    c.tick();
    v.push_back(c.current(au12));
  }
  // Onset 0.5 s = 30 ticks: linear rise, apex reached exactly at tick 30.
  EXPECT_NEAR(v[14], 4.0 * 15 / 30, 1e-9);
  EXPECT_LT(v[28], 4.0);
  EXPECT_DOUBLE_EQ(v[29], 4.0);
  // Apex held 1 s (ticks 30..90), then 0.25 s offset = 15 ticks.
  EXPECT_DOUBLE_EQ(v[89], 4.0);
  EXPECT_LT(v[90], 4.0);
  EXPECT_DOUBLE_EQ(v[104], 0.0);
  EXPECT_EQ(c.target(au12), 0.0);
}

TEST(Envelope, HoldsWithoutApexAndIsReplacedByASet) {
  AuController c(ControllerConfig{60, 1, 0.1});
  const ChannelId au1 = *channelByName("AU1L");
  c.apply(TargetRequest{{{au1, 2.0}}, std::nullopt, true, kApiSource, TargetRequest::Timing{0.1, -1.0, 0.1, Easing::EaseInOut}});
  for (int i = 0; i < 600; ++i) c.tick();
  EXPECT_DOUBLE_EQ(c.current(au1), 2.0);
  c.apply(TargetRequest{{{au1, 0.0}}, 1.0, true, kApiSource, std::nullopt});
  c.tick();
  EXPECT_DOUBLE_EQ(c.current(au1), 0.0);
}

TEST(Envelope, Easings) {
  EXPECT_EQ(ease(Easing::Linear, 0.25), 0.25);
  EXPECT_EQ(ease(Easing::EaseIn, 0.5), 0.25);
  EXPECT_EQ(ease(Easing::EaseOut, 0.5), 0.75);
  EXPECT_EQ(ease(Easing::EaseInOut, 0.5), 0.5);
  EXPECT_EQ(ease(Easing::EaseInOut, 1.0), 1.0);
  EXPECT_EQ(easingByName("ease-in-out"), Easing::EaseInOut);
  EXPECT_FALSE(easingByName("bounce"));
}

// Phase boundaries are whole ticks (round(seconds * tickHz)): values whose
// sums are inexact in binary (0.1 + 0.2 at 30 Hz) must not shift a phase.
TEST(Envelope, PhasesFallOnTheRoundedTicksAtAnyRate) {
  struct Case { int hz; double onset, apex, offset; };
  for (const Case k : {Case{30, 0.1, 0.2, 0.1}, Case{60, 0.3, 0.7, 0.2}, Case{90, 0.3, 1.1, 0.4},
                       Case{100, 0.07, 0.13, 0.05}, Case{120, 0.25, 0.35, 0.15}}) {
    SCOPED_TRACE(k.hz);
    AuController c(ControllerConfig{k.hz, 1, 0.1});
    const ChannelId au6 = *channelByName("AU6R");
    ASSERT_TRUE(c.apply(TargetRequest{{{au6, 3.0}}, std::nullopt, true, kApiSource,
                                      TargetRequest::Timing{k.onset, k.apex, k.offset, Easing::EaseInOut}}));
    const long rise = std::lround(k.onset * k.hz), fall = rise + std::lround(k.apex * k.hz),
               end = fall + std::lround(k.offset * k.hz);
    for (long t = 1; t <= end + 2; ++t) {
      c.tick();
      const double v = c.current(au6);
      // The apex is reached at tick `rise` and held through tick `fall`, where the offset starts.
      if (t < rise) {
        EXPECT_LT(v, 3.0) << "tick " << t;
      } else if (t <= fall) {
        EXPECT_EQ(v, 3.0) << "tick " << t;
      } else if (t < end) {
        EXPECT_LT(v, 3.0) << "tick " << t;
        EXPECT_GT(v, 0.0) << "tick " << t;
      } else {
        EXPECT_EQ(v, 0.0) << "tick " << t;
      }
    }
  }
}

TEST(Envelope, CoexistsWithSpeedApproachesOnOtherAus) {
  AuController c(ControllerConfig{60, 1, 0.1});
  const ChannelId au12 = *channelByName("AU12L"), au1 = *channelByName("AU1L"), au26 = *channelByName("AU26");
  // An envelope on AU12, then a merged speed set on AU1, then an OpenFACS-style
  // merged set on AU26: the envelope runs on undisturbed.
  ASSERT_TRUE(c.apply(TargetRequest{{{au12, 5.0}}, std::nullopt, true, kApiSource,
                                    TargetRequest::Timing{0.5, 0.5, 0.5, Easing::Linear}}));
  for (int i = 0; i < 10; ++i) c.tick();
  ASSERT_TRUE(c.apply(TargetRequest{{{au1, 4.0}}, 0.25, true, kApiSource, std::nullopt}));
  for (int i = 0; i < 10; ++i) c.tick();
  ASSERT_TRUE(c.apply(TargetRequest{{{au26, 2.0}}, 1.0, true, 7, std::nullopt}));
  for (int i = 0; i < 10; ++i) c.tick();
  EXPECT_EQ(c.current(au12), 5.0);  // tick 30 = 0.5 s: apex
  EXPECT_EQ(c.current(au26), 2.0);  // speed 1 snaps
  EXPECT_NEAR(c.current(au1), 4.0 * (1.0 - std::pow(0.75, 20)), 1e-9);
  for (int i = 0; i < 60; ++i) c.tick();
  EXPECT_EQ(c.current(au12), 0.0);  // envelope over
  EXPECT_EQ(c.current(au1), 4.0);   // approach unaffected by the envelope ending
  EXPECT_EQ(c.target(au26), 2.0);
}

TEST(Envelope, ObserversSeeTheTiming) {
  AuController c(ControllerConfig{60, 1, 0.1});
  std::vector<TargetChange> seen;
  c.addObserver([&](const TargetChange& t) { seen.push_back(t); });
  const ChannelId au4 = *channelByName("AU4L");
  c.apply(TargetRequest{{{au4, 2.0}}, std::nullopt, true, 3, TargetRequest::Timing{0.2, 0.1, 0.3, Easing::EaseOut}});
  ASSERT_EQ(seen.size(), 1u);
  ASSERT_TRUE(seen[0].envelope);
  EXPECT_EQ(seen[0].envelope->onset, 0.2);
  EXPECT_EQ(seen[0].envelope->easing, Easing::EaseOut);
  EXPECT_EQ(seen[0].source, 3u);
  for (int i = 0; i < 36; ++i) c.tick();
  ASSERT_EQ(seen.size(), 2u);  // the return to rest at the end of the offset
  EXPECT_EQ(seen[1].tick, 36u);
  EXPECT_EQ(seen[1].target, 0.0);
  EXPECT_FALSE(seen[1].envelope);
}
