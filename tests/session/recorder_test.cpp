// Recording: a live session (real UDP API plus a device-like source) replays
// to the same targets at the same ticks; a killed recording reads back.
#include "session/recorder.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>

#include "net/udp_client.hpp"
#include "runtime/rig_runtime.hpp"
#include "session/text_table.hpp"
#include "session/timeline_player.hpp"

using namespace facsrig;
using namespace facsrig::core;
using namespace facsrig::session;
using namespace facsrig::net;
using namespace facsrig::runtime;

namespace {

constexpr SourceId kPadSource = 0x5041;  // stands in for a gamepad

std::string tempPath(const std::string& name) {
  const std::string p = testing::TempDir() + "/" + name + "_" + std::to_string(::getpid());
  std::filesystem::remove(p);
  return p;
}

struct Sample {
  std::vector<double> target, current;
};

}  // namespace

TEST(Recorder, ALiveSessionReplaysToTheSameTargetsAtTheSameTicks) {
  setLogSink([](LogLevel, std::string_view) {});
  const std::string path = tempPath("session.csv");
  std::map<std::uint64_t, Sample> live;  // controller tick -> state the tick starts from
  std::uint64_t startTick = 0, endTick = 0;
  {
    RuntimeOptions o;
    o.controller = ControllerConfig{60, 3, 0.1};
    o.listen = Endpoint{"127.0.0.1", 0};
    o.idle = false;
    RigRuntime rig(o, RigProfile::permissive());
    std::string error;
    ASSERT_TRUE(rig.open(&error)) << error;
    AuController& setup = rig.controllerForSetup();
    startTick = setup.tickCount();
    auto recorder = Recorder::create(path, 60, startTick, &error);
    ASSERT_TRUE(recorder) << error;
    Recorder* r = recorder.get();
    setup.addObserver([r](const TargetChange& c) { r->observe(c); });
    rig.addTickHook([r](AuController& c) { r->flush(c.tickCount()); });
    // A device-like source: its own SourceId, merged sets on a schedule, and a release.
    rig.addTickHook([](AuController& c) {
      const std::uint64_t t = c.tickCount();
      if (t % 20 == 5 && t < 200)
        c.apply(TargetRequest{{{*channelByName("AU4L"), double(t % 3)}, {*channelByName("AU4R"), 1.5}}, 0.3, true,
                              kPadSource, std::nullopt});
      if (t == 210) c.release(kPadSource, 0.2);
    });
    std::mutex m;
    rig.addTickHook([&](AuController& c) {
      std::lock_guard lock(m);
      FaceState s = c.snapshot();
      live[c.tickCount()] = Sample{s.target, s.current};
    });
    rig.start();
    test::UdpClient client(rig.port());
    auto after = [&](int ticks) {
      const std::uint64_t now = rig.latest().tick;
      rig.waitForTickAfter(now + std::uint64_t(ticks) - 1, 2000);
    };
    const char* legacy =
        R"({"AU1": 3, "AU2": 3, "AU4": 0, "AU5": 3, "AU6": 0, "AU7": 0, "AU9": 0, "AU10": 0, "AU12": 0, "AU14": 0, )"
        R"("AU15": 0, "AU17": 0, "AU20": 0, "AU23": 0, "AU25": 0, "AU26": 3, "AU28": 0, "AU45": 0, "Speed": 0.05})";
    client.send(legacy);  // OpenFACS: no reply
    after(12);
    ASSERT_TRUE(client.request(R"({"cmd":"set","aus":{"AU12":4,"AU6L":"B"},"merge":true,"speed":0.2})"));
    after(9);
    ASSERT_TRUE(client.request(R"({"cmd":"set","aus":{"AU26":5},"onset":0.2,"apex":0.3,"offset":0.25,"easing":"ease-out"})"));
    after(15);
    ASSERT_TRUE(client.request(R"({"cmd":"preset","name":"surprise","intensity":3})"));
    after(40);
    ASSERT_TRUE(client.request(R"({"cmd":"set","aus":{"AU15":2},"merge":true,"speed":0.1})"));
    after(120);
    ASSERT_TRUE(client.request(R"({"cmd":"reset","speed":0.4})"));
    after(60);
    rig.stop();
    endTick = rig.latest().tick;
    ASSERT_TRUE(recorder->close(endTick)) << recorder->error();
    EXPECT_GT(recorder->rowsWritten(), 10u);
  }
  setLogSink(nullptr);

  std::vector<std::string> warnings;
  auto read = readTimelineFile(path, &warnings);
  ASSERT_TRUE(std::holds_alternative<Timeline>(read)) << std::get<std::string>(read);
  EXPECT_TRUE(warnings.empty());
  const Timeline& t = std::get<Timeline>(read);
  EXPECT_EQ(tickOf(t.duration(), 60), endTick - startTick);
  bool sawEnvelope = false;
  for (const auto& row : t.rows) sawEnvelope = sawEnvelope || row.envelope.has_value();
  EXPECT_TRUE(sawEnvelope);

  // Replay on a fresh controller: every tick starts from the same targets and currents.
  AuController face(ControllerConfig{60, 3, 0.1});
  face.idle().setAllEnabled(false);
  TimelinePlayer player(t, 60);
  player.start(startTick);
  for (std::uint64_t i = 0; i < startTick; ++i) face.tick();
  std::size_t compared = 0, changedTicks = 0;
  std::vector<double> previous(channelCount(), 0.0);
  for (std::uint64_t tick = startTick; tick < endTick; ++tick) {
    player.step(face);
    auto it = live.find(tick);
    ASSERT_NE(it, live.end()) << "tick " << tick;
    FaceState s = face.snapshot();
    for (ChannelId c = 0; c < channelCount(); ++c) {
      ASSERT_EQ(s.target[c], it->second.target[c]) << channel(c).name << " at tick " << tick;
      ASSERT_NEAR(s.current[c], it->second.current[c], 1e-12) << channel(c).name << " at tick " << tick;
    }
    if (s.target != previous) ++changedTicks;
    previous = s.target;
    ++compared;
    face.tick();
  }
  EXPECT_GT(compared, 250u);
  EXPECT_GT(changedTicks, 12u);  // the comparison covered real changes, from both sources
  EXPECT_TRUE(player.refused().empty());
  std::filesystem::remove(path);
}

TEST(Recorder, AKilledRecordingReadsBackEveryCompleteRow) {
  const std::string path = tempPath("killed.csv");
  std::string error;
  auto r = Recorder::create(path, 60, 100, &error);
  ASSERT_TRUE(r) << error;
  const ChannelId au12 = *channelByName("AU12L");
  for (std::uint64_t tick = 100; tick < 160; tick += 6) {
    r->observe(TargetChange{tick, au12, double(tick % 5) + 0.5, 0.1, 0});
    ASSERT_TRUE(r->flush(tick));  // the runtime flushes every tick
  }
  // Every flushed row is in the file already, before any close (as after a kill -9).
  std::string text = readTextFile(path, &error).value();
  const std::size_t rowsLines = std::size_t(std::count(text.begin(), text.end(), '\n'));
  EXPECT_EQ(rowsLines, 4u + 10u);  // 3 comment lines, header, 10 rows
  // Cut the file in the middle of the last row, as a crash while writing would.
  r.reset();  // (closing appends an end row; the cut text below replaces the file)
  text.resize(text.size() - 40);
  std::ofstream(path, std::ios::trunc | std::ios::binary) << text;

  std::vector<std::string> warnings;
  auto read = readTimelineFile(path, &warnings);
  ASSERT_TRUE(std::holds_alternative<Timeline>(read)) << std::get<std::string>(read);
  const Timeline& t = std::get<Timeline>(read);
  ASSERT_EQ(t.rows.size(), 9u);
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    EXPECT_EQ(tickOf(t.rows[i].time, 60), 6 * i);
    ASSERT_EQ(t.rows[i].values.size(), 1u);
    EXPECT_EQ(t.rows[i].values[0].value, double((100 + 6 * i) % 5) + 0.5);
  }
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find(path + ":14: damaged last line (cut short"), std::string::npos) << warnings[0];
  std::filesystem::remove(path);
}

TEST(Recorder, NeverOverwritesAnExistingFile) {
  const std::string path = tempPath("exists.csv");
  std::ofstream(path) << "precious\n";
  std::string error;
  EXPECT_FALSE(Recorder::create(path, 60, 0, &error));
  EXPECT_EQ(error, path + ": cannot create recording: File exists (it is never overwritten; choose another name)");
  EXPECT_EQ(readTextFile(path, &error).value(), "precious\n");
  std::filesystem::remove(path);
}

TEST(Recorder, GroupsChangesIntoRowsKeepingOrder) {
  const std::string path = tempPath("groups.csv");
  std::string error;
  auto r = Recorder::create(path, 60, 0, &error);
  ASSERT_TRUE(r);
  const ChannelId a = *channelByName("AU1L"), b = *channelByName("AU2L");
  r->observe(TargetChange{3, a, 1.0, 0.1, 0});
  r->observe(TargetChange{3, b, 2.0, 0.1, 0});  // same row
  r->observe(TargetChange{3, a, 4.0, 0.1, 0});  // AU1L again: a new row, so the last value wins on replay
  r->observe(TargetChange{3, b, 0.0, 0.1, 7});  // another source: another row
  r->observe(TargetChange{4, a, 2.0, 0.1, 0, TargetRequest::Timing{0.1, -1.0, 0.2, Easing::EaseIn}});
  ASSERT_TRUE(r->close(30));
  auto read = readTimelineFile(path, nullptr);
  ASSERT_TRUE(std::holds_alternative<Timeline>(read)) << std::get<std::string>(read);
  const Timeline& t = std::get<Timeline>(read);
  ASSERT_EQ(t.rows.size(), 5u);
  EXPECT_EQ(t.rows[0].values.size(), 2u);
  EXPECT_EQ(t.rows[1].values[0].value, 4.0);
  EXPECT_EQ(t.rows[2].values[0].channel, b);
  ASSERT_TRUE(t.rows[3].envelope);
  EXPECT_LT(t.rows[3].envelope->apex, 0.0);
  EXPECT_EQ(t.rows[3].envelope->easing, Easing::EaseIn);
  EXPECT_FALSE(t.rows[3].speed);
  EXPECT_TRUE(t.rows[4].values.empty());  // the end marker
  EXPECT_EQ(t.duration(), 0.5);
  std::filesystem::remove(path);
}

TEST(Recorder, ClosingWithoutAnEndTickStillGivesAValidTimeline) {
  const std::string path = tempPath("unclosed.csv");
  std::string error;
  {
    auto r = Recorder::create(path, 60, 10, &error);
    ASSERT_TRUE(r);
    r->observe(TargetChange{40, *channelByName("AU26"), 2.0, 0.3, 0});
    r->flush(41);
    r->close(12);  // an end before the last change is moved to it
  }
  auto read = readTimelineFile(path, nullptr);
  ASSERT_TRUE(std::holds_alternative<Timeline>(read)) << std::get<std::string>(read);
  EXPECT_EQ(tickOf(std::get<Timeline>(read).duration(), 60), 31u);
  std::filesystem::remove(path);
  {
    auto r = Recorder::create(path, 60, 0, &error);
    r->observe(TargetChange{5, *channelByName("AU26"), 2.0, 0.3, 0});
  }  // destroyed without close(): pending rows and the end are written
  read = readTimelineFile(path, nullptr);
  ASSERT_TRUE(std::holds_alternative<Timeline>(read)) << std::get<std::string>(read);
  EXPECT_EQ(std::get<Timeline>(read).rows.size(), 2u);
  std::filesystem::remove(path);
}
