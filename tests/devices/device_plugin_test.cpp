// The device plug-in inside a real RigRuntime: options, attach, the tick
// hook on the simulation thread, source names, and the status lines for the
// window overlay.
#include <CLI/CLI.hpp>
#include <gtest/gtest.h>

#include <chrono>

#include "plugins/devices/device_plugin.hpp"
#include "runtime/rig_runtime.hpp"

using namespace facsrig;
using namespace facsrig::core;
using namespace facsrig::plugins::devices;
using namespace facsrig::runtime;

namespace {
std::string statusOf(const RigRuntime& rig, const std::string& key) {
  for (const auto& [k, v] : rig.status())
    if (k == key) return v;
  return "(none)";
}
}  // namespace

TEST(DevicePlugin, ReplayDrivesTheRigAndPublishesBankAndMode) {
  CLI::App app;
  auto ext = makeDevicePlugin();
  ext->addOptions(app);
  app.parse("--no-devices --device-replay " FACSRIG_DEVICE_DATA "/alfred.replay.jsonl", false);
  RuntimeOptions o;
  o.udp = false;
  o.idle = false;
  RigRuntime rig(o, RigProfile::permissive());
  std::string err;
  ASSERT_TRUE(ext->attach(rig, &err)) << err;
  EXPECT_EQ(statusOf(rig, "bank"), "-");
  rig.start();
  FaceState s = rig.latest();
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (s.tick < 70 && std::chrono::steady_clock::now() < deadline) s = rig.waitForTickAfter(s.tick, 200);  // past 1 s of replay
  rig.stop();
  ext->detach();
  ASSERT_GE(s.tick, 70u);
  EXPECT_EQ(s.target[*channelByName("AU26")], 5.0);
  // The device's id carries its name, given by the runtime.
  EXPECT_EQ(rig.sourceName(rig.controllerForSetup().owner(*channelByName("AU26"))).rfind("replay:", 0), 0u);
  // The box (a fader map is not loaded here) has no mapping; the pad shows its bank.
  EXPECT_EQ(statusOf(rig, "bank"), "lower");
  EXPECT_EQ(statusOf(rig, "mode"), "direct");
}

TEST(DevicePlugin, ABadMappingRefusesToStart) {
  CLI::App app;
  auto ext = makeDevicePlugin();
  ext->addOptions(app);
  app.parse("--no-devices --mapping /nonexistent/map.json", false);
  RuntimeOptions o;
  o.udp = false;
  RigRuntime rig(o, RigProfile::permissive());
  std::string err;
  EXPECT_FALSE(ext->attach(rig, &err));
  EXPECT_EQ(err, "/nonexistent/map.json: cannot open file: No such file or directory");
}
