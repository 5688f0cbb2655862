#include "envelope.hpp"

#include <gtest/gtest.h>

#include "au_controller.hpp"

using namespace facsrig;

TEST(Envelope, ReachesApexAtTheRightTick) {
  AuController c(ControllerConfig{60, 1, 0.1});
  for (std::size_t b = 0; b < kIdleBehaviourCount; ++b) c.idle().setEnabled(IdleBehaviour(b), false);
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
