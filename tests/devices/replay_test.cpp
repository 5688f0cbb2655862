// Replay files: strict parsing with file:line: field: reason, and playback
// on simulation time through the same hub the devices use.
#include <gtest/gtest.h>

#include "input/device_hub.hpp"
#include "devices/replay_source.hpp"
#include "test_mappings.hpp"

using namespace facsrig;
using namespace facsrig::core;
using namespace facsrig::input;
using namespace facsrig::devices;
using namespace facsrig::test;

namespace {
std::string replayError(const std::string& text) {
  auto r = parseReplay(text, "take.jsonl");
  if (auto* e = std::get_if<std::string>(&r)) return *e;
  return "(accepted)";
}
const char* kAdd = R"({"t": 0, "device": "pad", "add": {"kind": "gamepad", "name": "Pad", "vid": "045e", "pid": "028e"}})";
}  // namespace

TEST(Replay, ErrorsNameTheFileLineAndField) {
  EXPECT_EQ(replayError(std::string(kAdd) + "\n{\"t\": 0.1, \"device\": \"pad\", \"control\": \"lefty\" \"value\": 1}"),
            "take.jsonl:2: line 1, column 54 (byte 54): syntax error while parsing object - unexpected string literal; expected '}'");
  EXPECT_EQ(replayError(std::string(kAdd) + "\n# comment\n\n{\"t\": 0.1, \"device\": \"pad\", \"control\": \"lx\", \"value\": 1}"),
            "take.jsonl:4: /control: not an SDL gamepad control name (leftx, lefty, ..., a, b, dpup, ...)");
  EXPECT_EQ(replayError(std::string(kAdd) + "\n{\"t\": 0.1, \"device\": \"pad\", \"control\": \"lefty\", \"value\": 3}"),
            "take.jsonl:2: /value: missing or not a number in -1..1");
  EXPECT_EQ(replayError(R"({"t": 1, "device": "pad", "control": "lefty", "value": 1})"),
            "take.jsonl:1: /device: \"pad\" is not plugged in at this point (add it first)");
  EXPECT_EQ(replayError(std::string(kAdd) + "\n" + R"({"t": 2, "device": "pad", "remove": true})" + "\n" +
                        R"({"t": 1, "device": "pad", "remove": true})"),
            "take.jsonl:3: /t: goes back in time (the previous line was at 2.000000 s)");
  EXPECT_EQ(replayError(R"({"t": 0, "device": "box", "add": {"kind": "hid"}})" "\n" R"({"t": 0, "device": "box", "report": "01 2"})"),
            "take.jsonl:2: /report: needs whole bytes (an even number of hex digits)");
  EXPECT_EQ(replayError(R"({"t": 0, "device": "box", "add": {"kind": "hid", "colour": 1}})"),
            "take.jsonl:1: /add/colour: unknown key (expected kind, name, manufacturer, vid, pid, guid, serial, usage_page, usage)");
  EXPECT_EQ(replayError(R"({"t": 0, "device": "box", "add": {"kind": "hid"}, "remove": true})"),
            "take.jsonl:1: /: give exactly one of add, remove, control (with value) or report");
}

TEST(Replay, PlaysOnSimulationTimeThroughTheHub) {
  auto src = ReplaySource::load(std::string(FACSRIG_DEVICE_DATA) + "/alfred.replay.jsonl");
  ASSERT_TRUE(std::holds_alternative<std::unique_ptr<ReplaySource>>(src)) << std::get<std::string>(src);
  ReplaySource* replay = std::get<std::unique_ptr<ReplaySource>>(src).get();
  DeviceHub hub({shippedMapping("alfred-gamepad.json"), shippedMapping("fader-box-8.json")}, 60);
  hub.addSource(std::move(std::get<std::unique_ptr<ReplaySource>>(src)));
  AuController c;
  double peakAu1 = 0.0;
  for (int i = 0; i < 60; ++i) {  // one simulated second
    hub.tick(c);
    c.tick();
    peakAu1 = std::max(peakAu1, c.target(ch("AU1L")));
  }
  EXPECT_TRUE(replay->finished());
  EXPECT_EQ(hub.attachedCount(), 2u);
  EXPECT_DOUBLE_EQ(peakAu1, 5.0);
  EXPECT_DOUBLE_EQ(c.target(ch("AU1L")), 0.0);  // the stick came back to rest in the same bank
  EXPECT_DOUBLE_EQ(c.target(ch("AU26")), 5.0);  // lower bank's right trigger
  EXPECT_DOUBLE_EQ(c.target(ch("AU15L")), 5.0); // fader 6 of the box
  const MappingEngine* box = hub.engine("replay:box");
  ASSERT_NE(box, nullptr);
  EXPECT_EQ(box->stats().shortReports, 1u);  // the truncated last report
}

TEST(Replay, UnplugInAReplayReleases) {
  auto r = parseReplay(std::string(kAdd) + "\n" + R"({"t": 0.05, "device": "pad", "control": "righttrigger", "value": 1})" + "\n" +
                           R"({"t": 0.5, "device": "pad", "remove": true})",
                       "take.jsonl");
  ASSERT_TRUE(std::holds_alternative<std::vector<TimedEvent>>(r));
  DeviceHub hub({shippedMapping("alfred-gamepad.json")}, 60);
  hub.addSource(std::make_unique<ReplaySource>(std::get<std::vector<TimedEvent>>(r)));
  AuController c;
  for (int i = 0; i < 20; ++i) {
    hub.tick(c);
    c.tick();
  }
  EXPECT_DOUBLE_EQ(c.target(ch("AU43L")), 5.0);
  for (int i = 0; i < 20; ++i) {
    hub.tick(c);
    c.tick();
  }
  EXPECT_DOUBLE_EQ(c.target(ch("AU43L")), 0.0);
  EXPECT_EQ(hub.stats().unplugged, 1u);
}
