// OSC in and out against independent clients: liblo's oscsend and oscdump,
// and python3-liblo; a real RigRuntime on loopback sockets.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <mutex>

#include "core/au_catalog.hpp"
#include "plugins/osc/osc_address_space.hpp"
#include "plugins/streams/osc_codec.hpp"
#include "plugins/osc/osc_plugin.hpp"
#include "plugins/streams/stream_plugin_test.hpp"
#include "plugins/streams/stream_test_support.hpp"
#include "../../tests/net/udp_client.hpp"

namespace facsrig {
using namespace facsrig::core;
using namespace facsrig::plugins::osc;
using namespace facsrig::plugins::streams;
namespace {

struct OscRig : test::StreamPluginTest {
  OscRig() : StreamPluginTest(makeOscPlugin(), "osc") {}
  double target(const char* ch) { return rig->latest().target[*channelByName(ch)]; }
  std::string pythonSetup() const {
    return "import liblo, sys, json\nt = liblo.Address('127.0.0.1', " + std::to_string(port) + ", liblo.UDP)\n";
  }
  std::string python(const std::string& body) { return test::runPython(pythonSetup() + body); }
};

TEST_F(OscRig, OscsendSetsAnAuAsANamedSource) {
  start({"--osc", "127.0.0.1:0"});
  ASSERT_NE(port, 0);
  test::Child send({"oscsend", "127.0.0.1", std::to_string(port), "/facsrig/au/AU12", "ff", "3.5", "1"});
  EXPECT_EQ(send.finish(), 0) << send.output();
  ASSERT_TRUE(test::waitUntil([&] { return target("AU12R") == 3.5; })) << target("AU12R");
  const std::string owner = rig->sourceName(rig->controllerForSetup().owner(*channelByName("AU12L")));
  EXPECT_EQ(owner.rfind("osc:127.0.0.1:", 0), 0u) << owner;
}

TEST_F(OscRig, PythonBundleAppliesWholeOrNotAtAll) {
  start({"--osc", ":0"});
  python("liblo.send(t, liblo.Bundle(liblo.Message('/facsrig/au/AU6', 2.0), liblo.Message('/facsrig/set', 'AU1', 1.5, 'merge', 1)))\n");
  ASSERT_TRUE(test::waitUntil([&] { return target("AU1L") == 1.5; }));
  EXPECT_EQ(target("AU6L"), 2.0);
  // One bad message (AU99) refuses the whole bundle: AU15 stays 0.
  python("liblo.send(t, liblo.Bundle(liblo.Message('/facsrig/au/AU15', 3.0), liblo.Message('/facsrig/au/AU99', 1.0)))\n"
         "liblo.send(t, liblo.Message('/facsrig/au/AU17', 2.0))\n");
  ASSERT_TRUE(test::waitUntil([&] { return target("AU17") == 2.0; }));  // sent after the bad bundle
  EXPECT_EQ(target("AU15L"), 0.0);
  EXPECT_GE(warningCount(), 1u);
}

TEST_F(OscRig, GetAnswersTheSender) {
  start({"--osc", "127.0.0.1:0"});
  const std::string out = python(
      "s = liblo.Server(0)\n"
      "got = []\n"
      "s.add_method(None, None, lambda path, args: got.append((path, args)))\n"
      "s.send(t, liblo.Message('/facsrig/au/AU26', 4.0, 1.0))\n"
      // Until a deadline, not a count of asks: each ask's replies come back
      // at once, so 200 asks took 0.1 s under ASan, before the tick that
      // applies AU26.
      "import time\n"
      "end, cur = time.time() + 20, []\n"
      "while time.time() < end:\n"
      "  s.send(t, liblo.Message('/facsrig/get'))\n"
      "  s.recv(100)\n"
      "  cur = [a for p, a in got if p == '/facsrig/current/AU26']\n"
      "  if cur and abs(cur[-1][0] - 4.0) < 1e-3: break\n"
      "reply = [a[0] for p, a in got if p == '/facsrig/reply']\n"
      "print('REPLY', json.loads(reply[-1])['ok'] if reply else None, 'AU26', cur[-1][0] if cur else None)\n");
  EXPECT_NE(out.find("REPLY True AU26 4.0"), std::string::npos) << out;
}

TEST_F(OscRig, MalformedPacketsAreCountedAndChangeNothing) {
  start({"--osc", "127.0.0.1:0"});
  test::UdpClient raw(port);
  raw.send("not osc at all!!");                                  // not OSC
  raw.send(encodeOsc({"/facsrig/au/AU12", {oscString("high")}}));  // wrong type
  raw.send(encodeOsc({"/facsrig/au/AU12", {oscFloat(9)}}));        // out of range
  raw.send(encodeOsc({"/facsrig/idle/dance", {oscInt(1)}}));       // unknown behaviour
  raw.send(encodeOsc({"/other/app", {}}));                         // not ours
  raw.send(encodeOsc({"/facsrig/au/AU2", {oscFloat(1)}}));         // a good one last
  ASSERT_TRUE(test::waitUntil([&] { return target("AU2L") == 1.0; }));
  EXPECT_EQ(target("AU12L"), 0.0);
  EXPECT_EQ(warningCount(), 5u);
  std::lock_guard lock(logMutex);
  EXPECT_NE(warnings[1].find("/facsrig/au/AU12"), std::string::npos) << warnings[1];
}

TEST_F(OscRig, SilentSenderReleasesItsAus) {
  start({"--osc", "127.0.0.1:0"});
  test::Child sender = test::pythonRepeating(pythonSetup(), "liblo.send(t, liblo.Message('/facsrig/au/AU4', 3.0))\n");
  ASSERT_TRUE(test::waitUntil([&] { return target("AU4L") == 3.0; })) << (sender.stop(), sender.output());
  sender.stop();
  ASSERT_TRUE(test::waitUntil([&] { return target("AU4L") == 0.0; }, 10000));  // a second of silence
}

TEST_F(OscRig, OscOutSendsChangedAusToOscdump) {
  const std::uint16_t dumpPort = test::freeUdpPort();
  test::Child dump({"oscdump", "-L", std::to_string(dumpPort)});
  start({"--osc-out", "127.0.0.1:" + std::to_string(dumpPort)});
  // Keep the value moving so a bundle goes out after oscdump is listening.
  rig->post([](AuController& c) { c.apply(TargetRequest{{{*channelByName("AU12L"), 5.0}}, 0.01, true, kApiSource, std::nullopt}); });
  ASSERT_TRUE(dump.waitForCount("/facsrig/au/AU12L f", 3)) << dump.output();
  // The first bundle has every channel; after it, only what changed.
  EXPECT_LE(dump.count("/facsrig/au/AU12R f"), 1u) << dump.output();
}

TEST(OscAddressSpace, MirrorsTheJsonCommands) {
  std::string error;
  auto cmd = oscToCommand({"/facsrig/preset", {oscString("happiness"), oscFloat(3)}}, &error);
  ASSERT_TRUE(cmd) << error;
  EXPECT_EQ(cmd->dump(), R"({"cmd":"preset","intensity":3.0,"name":"happiness"})");
  cmd = oscToCommand({"/facsrig/idle/blink", {{'F', 0, {}}}}, &error);
  EXPECT_EQ(cmd->dump(), R"({"blink":false,"cmd":"idle"})");
  cmd = oscToCommand({"/facsrig/reset", {oscFloat(0.2)}}, &error);
  EXPECT_EQ(cmd->dump(), R"({"cmd":"reset","speed":0.2})");
  cmd = oscToCommand({"/facsrig/freeze", {}}, &error);
  EXPECT_EQ(cmd->dump(), R"({"cmd":"freeze","on":true})");
  EXPECT_FALSE(oscToCommand({"/facsrig/set", {oscString("AU12")}}, &error));
  EXPECT_NE(error.find("expected arguments s f"), std::string::npos) << error;
  EXPECT_FALSE(oscToCommand({"/facsrig/set", {oscString("AU12"), oscFloat(1), oscString("AU12"), oscFloat(2)}}, &error));
}

}  // namespace
}  // namespace facsrig
