#include <gtest/gtest.h>

#include <cmath>

#include "core/au_controller.hpp"
#include "core/dynamics.hpp"

using namespace facsrig;
using namespace facsrig::core;

namespace {
ChannelId ch(const char* name) { return channelByName(name).value(); }

TargetRequest set(const char* name, double v, double speed, bool merge = true) {
  return TargetRequest{{{ch(name), v}}, speed, merge, kApiSource, std::nullopt};
}

AuController quiet(int hz) {
  AuController c(ControllerConfig{hz, 1, 0.1});
  c.idle().setAllEnabled(false);
  return c;
}
}  // namespace

TEST(Dynamics, ExactValuesAt60Hz) {
  for (double s : {0.05, 0.25, 0.5}) {
    AuController c = quiet(60);
    ASSERT_TRUE(c.apply(set("AU26", 3.0, s)));
    for (int n = 1; n <= 30; ++n) {
      c.tick();
      EXPECT_NEAR(c.current(ch("AU26")), 3.0 * (1.0 - std::pow(1.0 - s, n)), 1e-9) << "s=" << s << " n=" << n;
    }
  }
}

TEST(Dynamics, QuarterSpeedCoversAQuarterPerSixtieth) {
  AuController c = quiet(60);
  c.apply(set("AU1L", 4.0, 0.25));
  c.tick();
  EXPECT_DOUBLE_EQ(c.current(ch("AU1L")), 1.0);
  c.tick();
  EXPECT_DOUBLE_EQ(c.current(ch("AU1L")), 1.75);
}

TEST(Dynamics, SameMotionOverTimeAtOtherTickRates) {
  for (int hz : {30, 120, 240, 1000}) {
    AuController ref = quiet(60);
    AuController c = quiet(hz);
    ref.apply(set("AU12L", 5.0, 0.1));
    c.apply(set("AU12L", 5.0, 0.1));
    // Compare at whole multiples of both periods (every 0.5 s).
    for (int half = 1; half <= 6; ++half) {
      for (int i = 0; i < 30; ++i) ref.tick();
      for (int i = 0; i < hz / 2; ++i) c.tick();
      EXPECT_NEAR(c.current(ch("AU12L")), ref.current(ch("AU12L")), 1e-9) << hz << " Hz at " << half * 0.5 << " s";
    }
  }
}

TEST(Dynamics, SpeedOneJumpsAndZeroHolds) {
  AuController c = quiet(60);
  c.apply(set("AU4L", 2.0, 1.0));
  c.tick();
  EXPECT_DOUBLE_EQ(c.current(ch("AU4L")), 2.0);
  c.apply(set("AU4L", 5.0, 0.0));
  for (int i = 0; i < 100; ++i) c.tick();
  EXPECT_DOUBLE_EQ(c.current(ch("AU4L")), 2.0);
  EXPECT_DOUBLE_EQ(c.target(ch("AU4L")), 5.0);
}

TEST(Dynamics, PerAuSpeedsCoexist) {
  AuController c = quiet(60);
  c.apply(set("AU1L", 5.0, 0.5));
  c.apply(set("AU2L", 5.0, 0.1));
  c.tick();
  EXPECT_DOUBLE_EQ(c.current(ch("AU1L")), 2.5);
  EXPECT_DOUBLE_EQ(c.current(ch("AU2L")), 0.5);
}

TEST(Dynamics, ReplaceZeroesUnnamedMergeKeeps) {
  AuController c = quiet(60);
  c.apply(set("AU1L", 3.0, 1.0));
  c.apply(set("AU2L", 3.0, 1.0, /*merge=*/true));
  EXPECT_EQ(c.target(ch("AU1L")), 3.0);
  c.apply(set("AU2L", 3.0, 1.0, /*merge=*/false));
  EXPECT_EQ(c.target(ch("AU1L")), 0.0);
  EXPECT_EQ(c.target(ch("AU2L")), 3.0);
}

TEST(Dynamics, ReachesTargetExactly) {
  AuController c = quiet(60);
  c.apply(set("AU25", 2.0, 0.3));
  for (int i = 0; i < 200; ++i) c.tick();
  EXPECT_EQ(c.current(ch("AU25")), 2.0);
}

TEST(Dynamics, UnsupportedChannelsAreRefused) {
  AuController c = quiet(60);
  std::vector<bool> sup(channelCount(), false);
  sup[ch("AU1L")] = true;
  c.setSupported(sup);
  EXPECT_NE(c.check(set("AU2L", 1.0, 0.5)), "");
  EXPECT_FALSE(c.apply(set("AU2L", 1.0, 0.5)));
  EXPECT_EQ(c.target(ch("AU2L")), 0.0);
  EXPECT_TRUE(c.apply(set("AU2L", 0.0, 0.5)));  // zero is always fine
  EXPECT_TRUE(c.apply(set("AU1L", 1.0, 0.5)));
}

TEST(Dynamics, ReleaseOnlyTouchesTheSourcesChannels) {
  AuController c = quiet(60);
  TargetRequest pad = set("AU12L", 4.0, 1.0);
  pad.source = 7;
  c.apply(pad);
  c.apply(set("AU1L", 2.0, 1.0));
  c.tick();
  c.release(7, 0.5);
  EXPECT_EQ(c.target(ch("AU12L")), 0.0);
  EXPECT_EQ(c.target(ch("AU1L")), 2.0);
  c.tick();
  EXPECT_DOUBLE_EQ(c.current(ch("AU12L")), 2.0);  // smoothly, not a jump
}

TEST(Dynamics, FreezeHoldsTheShownExpression) {
  AuController c = quiet(60);
  c.apply(set("AU6L", 4.0, 0.5));
  c.tick();
  c.setFrozen(true);
  c.apply(set("AU6L", 0.0, 1.0));
  for (int i = 0; i < 10; ++i) c.tick();
  EXPECT_DOUBLE_EQ(c.current(ch("AU6L")), 2.0);
  c.setFrozen(false);
  c.apply(set("AU6L", 0.0, 1.0));
  c.tick();
  EXPECT_DOUBLE_EQ(c.current(ch("AU6L")), 0.0);
}

TEST(Dynamics, ObserverSeesEveryTargetChange) {
  AuController c = quiet(60);
  std::vector<TargetChange> seen;
  c.addObserver([&](const TargetChange& t) { seen.push_back(t); });
  c.apply(set("AU9L", 2.0, 0.2));
  c.apply(set("AU9L", 2.0, 0.2));  // no change: no event
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0].channel, ch("AU9L"));
  EXPECT_EQ(seen[0].target, 2.0);
  EXPECT_EQ(seen[0].speed, 0.2);
}

TEST(Dynamics, DeterministicForSameInputsAndSeed) {
  auto run = [] {
    AuController c(ControllerConfig{60, 42, 0.1});
    std::vector<double> trace;
    for (int i = 0; i < 2000; ++i) {
      if (i == 100) c.apply(set("AU45", 2.0, 0.3));
      c.tick();
      FaceState s = c.snapshot();
      trace.insert(trace.end(), s.output.begin(), s.output.end());
      trace.insert(trace.end(), s.idleValue.begin(), s.idleValue.end());
    }
    return trace;
  };
  EXPECT_EQ(run(), run());
}
