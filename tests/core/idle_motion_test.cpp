#include "core/idle_motion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "core/au_controller.hpp"

using namespace facsrig;
using namespace facsrig::core;

namespace {
void only(IdleMotion& idle, IdleBehaviour keep) {
  for (std::size_t b = 0; b < kIdleBehaviourCount; ++b) idle.setEnabled(IdleBehaviour(b), IdleBehaviour(b) == keep);
}
}  // namespace

TEST(IdleBlink, TenThousandBlinksAverageSixSeconds) {
  for (std::uint64_t seed : {1ull, 2ull, 12345ull}) {
    IdleMotion idle(seed, 60);
    only(idle, IdleBehaviour::Blink);
    std::vector<double> waits;
    std::uint64_t seen = 0;
    for (std::uint64_t t = 1; waits.size() < 10000; ++t) {
      const double wait = idle.lastBlinkWait();  // the wait that led to the coming blink
      idle.tick(t);
      if (idle.blinksStarted() != seen) {
        seen = idle.blinksStarted();
        waits.push_back(wait);
      }
    }
    const double mean = std::accumulate(waits.begin(), waits.end(), 0.0) / double(waits.size());
    double var = 0.0;
    for (double w : waits) var += (w - mean) * (w - mean);
    const double sd = std::sqrt(var / double(waits.size() - 1));
    EXPECT_NEAR(mean, 6.0, 6.0 * 0.02) << "seed " << seed;
    EXPECT_NEAR(sd, 2.0, 0.1) << "seed " << seed;
    EXPECT_GE(*std::min_element(waits.begin(), waits.end()), 0.1);
  }
}

TEST(IdleBlink, MeasuredIntervalsMatchTheDraws) {
  // Time from the end of one blink to the start of the next, measured from
  // the closure signal itself.
  IdleMotion idle(7, 60);
  only(idle, IdleBehaviour::Blink);
  std::vector<double> gaps;
  double lastEnd = -1.0;
  bool closed = false;
  double total = 0.0;
  for (std::uint64_t t = 1; gaps.size() < 2000; ++t) {
    idle.tick(t);
    const double time = double(t) / 60.0;
    const bool now = idle.blinkClosure() > 0.0;
    if (now && !closed && lastEnd >= 0.0) {
      gaps.push_back(time - lastEnd);
      total += time - lastEnd;
    }
    if (!now && closed) lastEnd = time;
    closed = now;
  }
  EXPECT_NEAR(total / double(gaps.size()), 6.0, 0.25);
}

TEST(IdleBlink, ShapeClosesThenOpensLinearlyIn360ms) {
  IdleMotion idle(3, 1000);
  only(idle, IdleBehaviour::Blink);
  std::uint64_t t = 1;
  while (idle.blinksStarted() == 0) idle.tick(t++);
  // Sample the whole blink at 1 kHz.
  std::vector<double> closure{idle.blinkClosure()};
  while (idle.blinkClosure() > 0.0) {
    idle.tick(t++);
    closure.push_back(idle.blinkClosure());
  }
  EXPECT_NEAR(double(closure.size()), 360.0, 2.0);
  const auto peak = std::max_element(closure.begin(), closure.end());
  EXPECT_NEAR(*peak, 1.0, 0.01);
  EXPECT_NEAR(double(peak - closure.begin()), 180.0, 2.0);
  for (std::size_t i = 1; i + 1 < closure.size(); ++i) {
    const double step = std::abs(closure[i] - closure[i - 1]);
    EXPECT_NEAR(step, 2.0 / 360.0, 1e-3) << i;  // linear both ways
  }
}

TEST(IdleBlink, AddsToAu45NeverBeyondFullClosure) {
  AuController c(ControllerConfig{60, 9, 0.1});
  const ChannelId au45 = *channelByName("AU45");
  c.apply(TargetRequest{{{au45, 4.0}}, 1.0, true, kApiSource, std::nullopt});
  double maxOut = 0.0;
  for (int i = 0; i < 60 * 60; ++i) {
    c.tick();
    maxOut = std::max(maxOut, c.output(au45));
    EXPECT_LE(c.output(au45), 5.0);
    EXPECT_GE(c.output(au45), c.current(au45));
  }
  EXPECT_EQ(maxOut, 5.0);
}

TEST(IdleBlink, DisabledMeansNoNewBlinks) {
  IdleMotion idle(5, 60);
  only(idle, IdleBehaviour::Mouth);
  for (std::uint64_t t = 1; t < 60 * 120; ++t) {
    idle.tick(t);
    ASSERT_EQ(idle.blinkClosure(), 0.0);
  }
  EXPECT_EQ(idle.blinksStarted(), 0u);
}

struct WalkCase {
  IdleChannel channel;
  IdleBehaviour behaviour;
  double equilibrium;  // where p = 1/2, clamped to the range
  double tolerance;
};

class IdleWalkTest : public ::testing::TestWithParam<WalkCase> {};

TEST_P(IdleWalkTest, StaysInRangeAndCentred) {
  const WalkCase w = GetParam();
  IdleMotion idle(2024, 60);
  only(idle, w.behaviour);
  double sum = 0.0;
  const std::uint64_t n = 60 * 60 * 30;  // 30 simulated minutes
  for (std::uint64_t t = 1; t <= n; ++t) {
    idle.tick(t);
    const double m = idle.walkValue(w.channel);
    ASSERT_GE(m, -1.0);
    ASSERT_LE(m, 1.0);
    sum += m;
  }
  EXPECT_NEAR(sum / double(n), w.equilibrium, w.tolerance) << idleChannelName(w.channel);
}

INSTANTIATE_TEST_SUITE_P(
    OpenFacsWalks, IdleWalkTest,
    ::testing::Values(
        // Mouth: p = 1 - (0.5 + 0.5 m) is 1/2 at m = 0.
        WalkCase{IdleChannel::MouthL, IdleBehaviour::Mouth, 0.0, 0.02},
        WalkCase{IdleChannel::MouthR, IdleBehaviour::Mouth, 0.0, 0.02},
        // Eyelids: p = 1 - (0.8 + 0.2 m) < 1/2 everywhere: the walk rests at -1.
        WalkCase{IdleChannel::EyelidL, IdleBehaviour::Eyelids, -0.97, 0.03},
        WalkCase{IdleChannel::EyelidR, IdleBehaviour::Eyelids, -0.97, 0.03},
        // Neck: p = 1 - (0.6 + 0.4 m) is 1/2 at m = -0.25.
        WalkCase{IdleChannel::NeckTwist, IdleBehaviour::Neck, -0.25, 0.05},
        WalkCase{IdleChannel::NeckTilt, IdleBehaviour::Neck, -0.25, 0.05}));

TEST(IdleWalk, StepSizesAreThePublishedOnes) {
  IdleMotion idle(11, 60);
  std::array<double, kIdleChannelCount> prev{};
  for (std::size_t k = 0; k < kIdleChannelCount; ++k) prev[k] = idle.walkValue(IdleChannel(k));
  int moved[kIdleChannelCount] = {};
  for (std::uint64_t t = 1; t <= 6000; ++t) {
    idle.tick(t);
    for (std::size_t k = 0; k < kIdleChannelCount; ++k) {
      const double d = std::abs(idle.walkValue(IdleChannel(k)) - prev[k]);
      const double step = k < 4 ? 0.02 : 0.001;
      if (d > 0) {
        ++moved[k];
        if (std::abs(idle.walkValue(IdleChannel(k))) < 1.0) {
          EXPECT_NEAR(d, step, 1e-12);
        }
      }
      prev[k] = idle.walkValue(IdleChannel(k));
    }
  }
  // Moves with probability 0.8 per step (eyelids sit at -1 and often cannot move down).
  for (std::size_t k : {0u, 1u, 4u, 5u}) EXPECT_NEAR(moved[k] / 6000.0, 0.8, 0.03) << k;
}

TEST(IdleWalk, SameSeedSameMotionAnyTickRate) {
  IdleMotion a(99, 60), b(99, 240), c(100, 60);
  for (std::uint64_t t = 1; t <= 600; ++t) {
    a.tick(t);
    for (int k = 0; k < 4; ++k) b.tick((t - 1) * 4 + std::uint64_t(k) + 1);
    c.tick(t);
  }
  int differ = 0;
  for (std::size_t k = 0; k < kIdleChannelCount; ++k) {
    EXPECT_EQ(a.walkValue(IdleChannel(k)), b.walkValue(IdleChannel(k)));
    differ += a.walkValue(IdleChannel(k)) != c.walkValue(IdleChannel(k));
  }
  EXPECT_GT(differ, 0);
}

TEST(IdleWalk, ToggleFadesGainAndFreezesTheWalk) {
  IdleMotion idle(4, 60);
  for (std::uint64_t t = 1; t <= 120; ++t) idle.tick(t);
  idle.setEnabled(IdleBehaviour::Mouth, false);
  const double held = idle.walkValue(IdleChannel::MouthL);
  idle.tick(121);
  EXPECT_NEAR(idle.gain(IdleBehaviour::Mouth), 1.0 - 1.0 / 30.0, 1e-12);  // 0.5 s fade
  for (std::uint64_t t = 122; t <= 240; ++t) idle.tick(t);
  EXPECT_EQ(idle.gain(IdleBehaviour::Mouth), 0.0);
  EXPECT_EQ(idle.walkValue(IdleChannel::MouthL), held);
  EXPECT_EQ(idle.gain(IdleBehaviour::Neck), 1.0);
}

TEST(IdleMotion, SettleEndsTheFadesAtOnce) {
  IdleMotion m(1, 60);
  m.setEnabled(IdleBehaviour::Blink, false);
  m.tick(1);
  EXPECT_GT(m.gain(IdleBehaviour::Blink), 0.9);  // fading out over 0.5 s
  m.settle();
  EXPECT_EQ(m.gain(IdleBehaviour::Blink), 0.0);
  EXPECT_EQ(m.gain(IdleBehaviour::Neck), 1.0);
}
