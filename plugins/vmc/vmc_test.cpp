// The VMC protocol against independent clients (python3-liblo sends, liblo's
// oscdump receives) and end to end between two facsrig processes.
#include <gtest/gtest.h>

#include <cmath>
#include <mutex>
#include <nlohmann/json.hpp>

#include "core/au_catalog.hpp"
#include "plugins/streams/osc_codec.hpp"
#include "plugins/streams/stream_plugin_test.hpp"
#include "plugins/streams/stream_test_support.hpp"
#include "plugins/vmc/vmc_plugin.hpp"
#include "plugins/vmc/vrm_presets.hpp"
#include "../../tests/net/udp_client.hpp"

namespace facsrig {
using namespace facsrig::core;
using namespace facsrig::plugins::streams;
using namespace facsrig::plugins::vmc;
namespace {

using nlohmann::json;

struct VmcRig : test::StreamPluginTest {
  VmcRig() : StreamPluginTest(makeVmcPlugin(), "vmc-in") {}
  double target(const char* ch) { return rig->latest().target[*channelByName(ch)]; }
  std::string pythonSetup() const {
    return "import liblo, math\nt = liblo.Address('127.0.0.1', " + std::to_string(port) +
           ", liblo.UDP)\nVal = '/VMC/Ext/Blend/Val'\n";
  }
  std::string python(const std::string& body) { return test::runPython(pythonSetup() + body); }
};

TEST_F(VmcRig, PerfectSyncShapesAndTheHeadBoneBecomeAus) {
  start({"--vmc-in", "127.0.0.1:0"});
  // Sent until the test has read it: a second of silence would release it.
  test::Child sender = test::pythonRepeating(
      pythonSetup(),
      "h = math.radians(18) / 2\n"  // 18 degrees to the left: AU51 at 2
      "liblo.send(t, liblo.Bundle(liblo.Message(Val, 'BrowInnerUp', 0.6), liblo.Message(Val, 'mouthSmile_L', 0.8),\n"
      "  liblo.Message(Val, 'EyeBlinkRight', 1.0), liblo.Message('/VMC/Ext/Blend/Apply'),\n"
      "  liblo.Message('/VMC/Ext/Bone/Pos', 'Head', 0.0, 0.0, 0.0, 0.0, math.sin(h), 0.0, math.cos(h))))\n");
  ASSERT_TRUE(test::waitUntil([&] { return target("AU51") > 0; })) << (sender.stop(), sender.output());
  EXPECT_NEAR(target("AU1L"), 3.0, 0.1);
  EXPECT_NEAR(target("AU1R"), 3.0, 0.1);
  EXPECT_NEAR(target("AU12L"), 4.0, 0.1);
  EXPECT_NEAR(target("AU12R"), 0.0, 0.1);
  EXPECT_NEAR(target("AU43R"), 5.0, 0.1);
  EXPECT_NEAR(target("AU51"), 2.0, 0.01);
  EXPECT_EQ(rig->sourceName(rig->controllerForSetup().owner(*channelByName("AU12L"))).rfind("vmc:127.0.0.1:", 0), 0u);
}

TEST_F(VmcRig, VrmPresetsAndAMalformedPacketRefusedWhole) {
  start({"--vmc-in", "127.0.0.1:0"});
  python("liblo.send(t, liblo.Bundle(liblo.Message(Val, 'Sorrow', 1.0), liblo.Message(Val, 'BrowInnerUp', 'lots'),\n"
         "  liblo.Message('/VMC/Ext/Blend/Apply')))\n"
         "liblo.send(t, liblo.Bundle(liblo.Message(Val, 'Joy', 0.6), liblo.Message('/VMC/Ext/Blend/Apply')))\n");
  ASSERT_TRUE(test::waitUntil([&] { return target("AU12L") > 0; }));
  EXPECT_NEAR(target("AU6L"), 3.0, 1e-6);
  EXPECT_NEAR(target("AU12R"), 3.0, 1e-6);
  EXPECT_EQ(target("AU15L"), 0.0);  // Sorrow came in the refused packet
  std::lock_guard lock(logMutex);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("/VMC/Ext/Blend/Val: expected s f"), std::string::npos) << warnings[0];
}

TEST_F(VmcRig, VmcOutSendsBlendShapesAndTheHeadEveryTick) {
  const std::uint16_t dumpPort = test::freeUdpPort();
  test::Child dump({"oscdump", "-L", std::to_string(dumpPort)});
  start({"--vmc-out", "127.0.0.1:" + std::to_string(dumpPort)});
  rig->post([](AuController& c) {
    c.apply(TargetRequest{{{*channelByName("AU12L"), 5.0}, {*channelByName("AU51"), 5.0}}, 1.0, true, kApiSource, std::nullopt});
  });
  ASSERT_TRUE(dump.waitFor("\"MouthSmileLeft\" 1.0")) << dump.output().substr(0, 2000);
  EXPECT_TRUE(dump.waitFor("/VMC/Ext/Blend/Apply"));
  EXPECT_TRUE(dump.waitFor("/VMC/Ext/Bone/Pos sfffffff \"Head\""));
}

TEST(VrmPresets, KnowsBothVrmVersionsCaseInsensitively) {
  ASSERT_TRUE(vrmPreset("Joy"));
  EXPECT_EQ(vrmPreset("JOY"), vrmPreset("Joy"));
  ASSERT_TRUE(vrmPreset("happy"));  // VRM 1.0's name for Joy
  EXPECT_EQ(vrmPreset("happy")->size(), vrmPreset("joy")->size());
  EXPECT_TRUE(vrmPreset("blinkLeft"));
  EXPECT_FALSE(vrmPreset("Dance"));
}

// Two real facsrig processes: A's --vmc-out into B's --vmc-in.
TEST(VmcRoundTrip, FacsrigIntoFacsrigReproducesTheAus) {
  const std::uint16_t apiA = test::freeUdpPort(), vmc = test::freeUdpPort(), apiB = test::freeUdpPort();
  test::Child b({FACSRIG_BINARY, "--headless", "--no-idle", "--no-devices", "--listen", "127.0.0.1:" + std::to_string(apiB),
                 "--vmc-in", "127.0.0.1:" + std::to_string(vmc)});
  ASSERT_TRUE(b.waitFor("Ctrl-C stops", 30000)) << b.output();
  test::Child a({FACSRIG_BINARY, "--headless", "--no-idle", "--no-devices", "--listen", "127.0.0.1:" + std::to_string(apiA),
                 "--vmc-out", "127.0.0.1:" + std::to_string(vmc)});
  ASSERT_TRUE(a.waitFor("Ctrl-C stops", 30000)) << a.output();
  test::UdpClient clientA(apiA), clientB(apiB);
  const json set = {{"cmd", "set"}, {"speed", 1},
                    {"aus", {{"AU1", 2}, {"AU2L", 3}, {"AU12", 3}, {"AU6R", 1.5}, {"AU26", 4}, {"AU9", 2},
                             {"AU51", 2}, {"AU54", 1}, {"AU15", 2.5}}}};
  auto reply = clientA.request(set.dump());
  ASSERT_TRUE(reply);
  ASSERT_EQ(json::parse(*reply)["ok"], true) << *reply;
  json want, got;
  long id = 1;
  auto current = [&](test::UdpClient& c) {
    auto r = c.requestWithId(R"({"cmd":"get","all":true})", id++);
    return r ? json::parse(*r)["current"] : json();
  };
  double worst = 1e9;
  std::string where;
  test::waitUntil([&] {
    want = current(clientA);
    got = current(clientB);
    if (want.is_null() || got.is_null()) return false;
    worst = 0;
    for (const auto& [ch, v] : want.items()) {
      const double d = std::abs(v.get<double>() - got.value(ch, -100.0));
      if (d > worst) worst = d, where = ch;
    }
    return want.value("AU26", 0.0) == 4.0 && worst <= 0.1;
  }, 20000);
  EXPECT_LE(worst, 0.1) << "worst channel " << where << "\nA: " << want.dump() << "\nB: " << got.dump();
  EXPECT_NEAR(got.value("AU12L", 0.0), 3.0, 0.1);
  EXPECT_NEAR(got.value("AU51", 0.0), 2.0, 0.1);
  EXPECT_EQ(a.stop(), 0);
  EXPECT_EQ(b.stop(), 0);
}

}  // namespace
}  // namespace facsrig
