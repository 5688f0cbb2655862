// The timeline player on the fixed tick, and offline frame stepping.
#include "session/timeline_player.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "session/frame_stepper.hpp"

using namespace facsrig;
using namespace facsrig::core;
using namespace facsrig::session;

namespace {

Timeline csv(const std::string& text) {
  auto r = parseTimelineCsv(text, "t.csv", nullptr);
  if (auto* e = std::get_if<std::string>(&r)) ADD_FAILURE() << *e;
  return std::get_if<Timeline>(&r) ? std::get<Timeline>(r) : Timeline{};
}

AuController quietFace(int hz = 60) {
  AuController c(ControllerConfig{hz, 1, 0.1});
  c.idle().setAllEnabled(false);
  return c;
}

}  // namespace

TEST(TimelinePlayer, AppliesRowsExactlyAtRoundedTicks) {
  AuController face = quietFace();
  for (int i = 0; i < 7; ++i) face.tick();  // playback starts mid-session: times are relative
  TimelinePlayer player(csv("time,AU12,AU1L,speed\n0,2,,1\n0.5,4,,1\n0.51,,3,1\n1.0,,,\n"), 60);
  const ChannelId au12 = *channelByName("AU12R"), au1 = *channelByName("AU1L");
  std::vector<double> target12, target1;
  for (int i = 0; i < 70; ++i) {
    player.step(face);
    target12.push_back(face.target(au12));
    target1.push_back(face.target(au1));
    EXPECT_EQ(player.finished(face.tickCount()), i >= 60) << i;
    face.tick();
  }
  EXPECT_EQ(player.startTick(), 7u);
  EXPECT_EQ(target12[0], 2.0);   // time 0: before the first tick
  EXPECT_EQ(target12[29], 2.0);
  EXPECT_EQ(target12[30], 4.0);  // 0.5 s = tick 30
  EXPECT_EQ(target1[30], 0.0);
  EXPECT_EQ(target1[31], 3.0);   // 0.51 s * 60 = 30.6 rounds to tick 31
  EXPECT_EQ(face.owner(au12), kTimelineSource);
  EXPECT_EQ(player.rowsApplied(), 4u);
  EXPECT_EQ(player.endTick(), 60u);
}

TEST(TimelinePlayer, RefusesWholeRowsTheFaceCannotShow) {
  AuController face = quietFace();
  std::vector<bool> supported(channelCount(), true);
  supported[*channelByName("AU26")] = false;
  face.setSupported(supported);
  TimelinePlayer player(csv("time,AU12,AU26\n0,2,3\n0.1,1,\n"), 60);
  for (int i = 0; i < 10; ++i) {
    player.step(face);
    face.tick();
  }
  ASSERT_EQ(player.refused().size(), 1u);
  EXPECT_EQ(player.refused()[0], "t.csv:2: AU26 is not supported by this face");
  EXPECT_EQ(face.target(*channelByName("AU12L")), 1.0);  // the next row still applies
}

TEST(TimelinePlayer, EnvelopeRowsReachTheirApexAtTheRightTick) {
  // Onset 0.3 s from time 0.5 s at 90 Hz: start tick 45, apex at tick 45 + 27 = 72,
  // held 0.4 s (36 ticks) to tick 108, back to 0 over 0.2 s (18 ticks) at tick 126.
  AuController face = quietFace(90);
  TimelinePlayer player(csv("time,AU6,onset,apex,offset,easing\n0.5,4,0.3,0.4,0.2,ease-in-out\n2,,,,,\n"), 90);
  const ChannelId au6 = *channelByName("AU6L");
  std::vector<double> v{0.0};
  while (face.tickCount() < 140) {
    player.step(face);
    face.tick();
    v.push_back(face.current(au6));  // v[t] = after tick t
  }
  EXPECT_EQ(v[45], 0.0);
  EXPECT_GT(v[46], 0.0);
  EXPECT_LT(v[71], 4.0);
  EXPECT_EQ(v[72], 4.0);
  EXPECT_EQ(v[108], 4.0);
  EXPECT_LT(v[109], 4.0);
  EXPECT_GT(v[125], 0.0);
  EXPECT_EQ(v[126], 0.0);
}

TEST(FrameStepper, TwoSecondsAtThirtyFpsGiveSixtyFramesWithTheRightStates) {
  // AU12 snaps to 5 at 1 s, AU1 approaches 4 from 0 at speed 0.5 per 1/60 s.
  const Timeline t = csv("time,AU12,AU1,speed\n0,0,4,0.5\n1.0,5,,1\n2.0,,,\n");
  AuController face = quietFace(60);
  TimelinePlayer player(t, 60);
  FrameStepper frames(face, player, 30.0);
  EXPECT_EQ(frames.frames(), 60u);
  std::vector<FaceState> states;
  FaceState s;
  while (frames.next(s)) states.push_back(s);
  ASSERT_EQ(states.size(), 60u);
  const ChannelId au12 = *channelByName("AU12L"), au1 = *channelByName("AU1R");
  for (std::size_t k = 0; k < states.size(); ++k) {
    SCOPED_TRACE(k);
    EXPECT_EQ(states[k].tick, 2 * k);  // frame k at k/30 s = tick 2k
    EXPECT_EQ(states[k].target[au1], 4.0);
    EXPECT_NEAR(states[k].current[au1], 4.0 * (1.0 - std::pow(0.5, double(2 * k))), 1e-9);
    EXPECT_EQ(states[k].target[au12], k >= 30 ? 5.0 : 0.0);  // the row at 1 s is in frame 30
    EXPECT_EQ(states[k].current[au12], k >= 31 ? 5.0 : 0.0); // and shown once a tick has run
  }
  EXPECT_FALSE(frames.next(s));
}

TEST(FrameStepper, FrameTicksAtRatesThatDoNotDivide) {
  EXPECT_EQ(frameCount(2.0, 30.0), 60u);
  EXPECT_EQ(frameCount(2.0, 25.0), 50u);
  EXPECT_EQ(frameCount(1.01, 25.0), 26u);  // frames 0..25 (25 * 0.04 = 1.0 < 1.01)
  EXPECT_EQ(frameCount(0.0, 30.0), 1u);    // a still
  EXPECT_EQ(frameCount(0.1, 29.97), 3u);
  EXPECT_EQ(tickOfFrame(1, 25.0, 60), 2u);  // 2.4 ticks: the latest tick at or before 0.04 s
  EXPECT_EQ(tickOfFrame(5, 25.0, 60), 12u);
  EXPECT_EQ(tickOfFrame(3, 30.0, 90), 9u);
  EXPECT_EQ(tickOfFrame(7, 0.1 * 300, 60), 14u);  // 30.000000000000004 fps still lands on tick 14
}
