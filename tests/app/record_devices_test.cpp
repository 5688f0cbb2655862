// --record-devices: a take recorded from the devices is a --device-replay
// file that plays back the same events at the same simulation ticks.
#include <CLI/CLI.hpp>
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <sstream>

#include "plugins/devices/device_plugin.hpp"
#include "devices/device_recorder.hpp"
#include "devices/replay_source.hpp"
#include "runtime/rig_runtime.hpp"
#include "support/run_command.hpp"
#include "test_glb.hpp"

using namespace facsrig;
using namespace facsrig::core;
using namespace facsrig::plugins::devices;
using namespace facsrig::devices;
using namespace facsrig::runtime;
using namespace facsrig::input;

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<TimedEvent> parsed(const std::string& path) {
  auto r = parseReplay(slurp(path), path);
  if (auto* e = std::get_if<std::string>(&r)) {
    ADD_FAILURE() << *e;
    return {};
  }
  return std::get<std::vector<TimedEvent>>(r);
}

// Runs the rig with the device extension and `args` until `ticks` have passed.
FaceState runRig(const std::string& args, std::uint64_t ticks) {
  CLI::App app;
  auto ext = makeDevicePlugin();
  ext->addOptions(app);
  app.parse(args, false);
  RuntimeOptions o;
  o.udp = false;
  o.idle = false;
  RigRuntime rig(o, RigProfile::permissive());
  std::string err;
  EXPECT_TRUE(ext->attach(rig, &err)) << err;
  rig.start();
  FaceState s = rig.latest();
  // A generous deadline only so a broken rig cannot hang the suite; no timing is asserted.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (s.tick < ticks && std::chrono::steady_clock::now() < deadline) s = rig.waitForTickAfter(s.tick, 200);
  rig.stop();
  ext->detach();
  EXPECT_GE(s.tick, ticks);
  return s;
}

}  // namespace

TEST(RecordDevices, ATakeRecordsAsAReplayThatPlaysTheSame) {
  const std::string take = FACSRIG_APP_DATA "/take_hold.jsonl";
  const std::string rec = facsrig::test::tempDir() + "/recorded.jsonl";
  const std::string map = " --no-devices --mapping " FACSRIG_APP_DATA "/fader4.json";
  const FaceState first = runRig(map + " --device-replay " + take + " --record-devices " + rec, 90);

  const auto original = parsed(take), recorded = parsed(rec);
  ASSERT_EQ(recorded.size(), original.size()) << slurp(rec);
  for (std::size_t i = 0; i < original.size(); ++i) {
    const DeviceEvent &a = original[i].event, &b = recorded[i].event;
    EXPECT_EQ(int(b.type), int(a.type)) << i;
    EXPECT_EQ(b.device, a.device) << i;  // the replay's name is kept
    EXPECT_EQ(b.report, a.report) << i;
    // Events arrive at the first tick at or after their time.
    EXPECT_GE(recorded[i].time, original[i].time - 1e-6) << i;
    EXPECT_LT(recorded[i].time, original[i].time + 1.0 / 60 + 1e-6) << i;
  }
  EXPECT_EQ(recorded[0].event.info.vendorId, 0x1209);
  EXPECT_EQ(recorded[0].event.info.productId, 0x4f4b);
  EXPECT_EQ(recorded[0].event.info.name, "4-fader box");

  // Played back, the recording gives the same face.
  const FaceState again = runRig(map + " --device-replay " + rec, 90);
  const ChannelId au17 = resolveAuKey("AU17")->front();
  EXPECT_GT(first.target[au17], 3.0);
  EXPECT_EQ(again.target[au17], first.target[au17]);
}

TEST(RecordDevices, GamepadControlsAndUnplugRoundTrip) {
  DeviceEvent add;
  add.type = DeviceEvent::Type::Added;
  add.device = "sdl:0300abcd:0";
  add.info.kind = DeviceKind::Gamepad;
  add.info.name = "Pad \"one\"";
  add.info.vendorId = 0x045e;
  add.info.productId = 0x028e;
  add.info.guid = "030000005e0400008e02000014010000";
  DeviceEvent axis;
  axis.device = add.device;
  axis.control = "lefty";
  axis.value = -0.25;
  DeviceEvent gone;
  gone.type = DeviceEvent::Type::Removed;
  gone.device = add.device;
  const std::string text = replayLine(0, add) + "\n" + replayLine(0.5, axis) + "\n" + replayLine(1.25, gone) + "\n";
  auto r = parseReplay(text, "mem");
  ASSERT_TRUE(std::holds_alternative<std::vector<TimedEvent>>(r)) << std::get<std::string>(r) << "\n" << text;
  const auto& ev = std::get<std::vector<TimedEvent>>(r);
  ASSERT_EQ(ev.size(), 3u);
  EXPECT_EQ(ev[0].event.info.name, "Pad \"one\"");
  EXPECT_EQ(ev[0].event.info.guid, add.info.guid);
  EXPECT_EQ(ev[1].event.control, "lefty");
  EXPECT_EQ(ev[1].event.value, -0.25);
  EXPECT_EQ(ev[1].time, 0.5);
  EXPECT_EQ(int(ev[2].event.type), int(DeviceEvent::Type::Removed));
}

TEST(RecordDevices, AnExistingFileIsNeverOverwritten) {
  const std::string rec = facsrig::test::tempDir() + "/exists.jsonl";
  std::ofstream(rec) << "keep\n";
  auto r = facsrig::test::runFacsrig("--headless --no-devices --listen 127.0.0.1:0 --duration 0.1 --record-devices " + rec);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("--record-devices " + rec + ": cannot create file: File exists"), std::string::npos) << r.output;
  EXPECT_EQ(slurp(rec), "keep\n");
}
