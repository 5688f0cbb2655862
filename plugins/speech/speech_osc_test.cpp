// "say" over OSC: liblo's oscsend talks to the osc plug-in, which runs the
// speech plug-in's "say" through the API's command layer as its named OSC
// source (no second implementation). A real RigRuntime on loopback.
#include <CLI/CLI.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <mutex>

#include "core/au_catalog.hpp"
#include "plugins/osc/osc_address_space.hpp"
#include "plugins/osc/osc_plugin.hpp"
#include "plugins/speech/speech_plugin.hpp"
#include "plugins/streams/stream_test_support.hpp"

namespace facsrig {
using namespace facsrig::core;
using namespace facsrig::plugins::osc;
using namespace facsrig::plugins::speech;
using namespace facsrig::plugins::streams;
using namespace facsrig::plugins;
using namespace facsrig::runtime;
namespace {

struct OscSpeechRig : ::testing::Test {
  std::unique_ptr<Plugin> osc = makeOscPlugin(), speech = makeSpeechPlugin();
  std::unique_ptr<RigRuntime> rig;
  std::mutex logMutex;
  std::vector<std::string> warnings;
  std::uint16_t port = 0;

  void SetUp() override {
    setLogSink([this](LogLevel level, std::string_view m) {
      std::lock_guard lock(logMutex);
      if (level == LogLevel::Warn) warnings.emplace_back(m);
    });
    CLI::App app;
    osc->addOptions(app);
    speech->addOptions(app);
    const char* argv[] = {"facsrig", "--osc", "127.0.0.1:0", "--no-speech-audio"};
    app.parse(4, const_cast<char**>(argv));
    RuntimeOptions o;
    o.udp = false;
    o.idle = false;
    rig = std::make_unique<RigRuntime>(o, RigProfile::permissive());
    std::string error;
    ASSERT_TRUE(speech->attach(*rig, &error)) << error;
    ASSERT_TRUE(osc->attach(*rig, &error)) << error;
    rig->start();
    port = test::statusPort(*rig, "osc");
  }
  void TearDown() override {
    if (rig) rig->stop();
    osc->detach();
    speech->detach();
    setLogSink(nullptr);
  }
  double mouth() {
    const FaceState f = rig->latest();
    return f.current[*channelByName("AU26")] + f.current[*channelByName("AU24")];
  }
  bool warned(const std::string& what) {
    std::lock_guard lock(logMutex);
    for (const auto& w : warnings)
      if (w.find(what) != std::string::npos) return true;
    return false;
  }
  int oscsend(std::vector<std::string> args) {
    args.insert(args.begin(), {"oscsend", "127.0.0.1", std::to_string(port)});
    test::Child send(args);
    return send.finish();
  }
};

TEST_F(OscSpeechRig, OscsendSaysAndStops) {
  ASSERT_NE(port, 0);
  ASSERT_EQ(oscsend({"/facsrig/say", "ssi", "Bob bought a banana and a map of the bay.", "en-us", "140"}), 0);
  ASSERT_TRUE(test::waitUntil([&] { return mouth() > 1.0; }, 20000)) << mouth();
  ASSERT_EQ(oscsend({"/facsrig/say/stop"}), 0);
  ASSERT_TRUE(test::waitUntil([&] { return mouth() < 1e-3; }, 20000)) << mouth();
  EXPECT_FALSE(warned("osc:"));
}

TEST_F(OscSpeechRig, RefusalsAreCountedAndLeaveTheFaceAlone) {
  // Unknown voice: found by espeak-ng on the worker, refused in the deferred reply.
  ASSERT_EQ(oscsend({"/facsrig/say", "ss", "hello there", "xx-nope"}), 0);
  ASSERT_TRUE(test::waitUntil([&] { return warned("voice 'xx-nope': not an espeak-ng voice"); }, 20000));
  ASSERT_EQ(oscsend({"/facsrig/say", "s", ""}), 0);
  ASSERT_TRUE(test::waitUntil([&] { return warned("/text: text is empty"); }, 20000));
  ASSERT_EQ(oscsend({"/facsrig/say", "i", "3"}), 0);
  ASSERT_TRUE(test::waitUntil([&] { return warned("expected arguments s [s [i]]"); }, 20000));
  const FaceState f = rig->waitForTickAfter(rig->latest().tick + 3, 5000);
  EXPECT_EQ(f.current[*channelByName("AU26")], 0.0);
}

TEST(OscSpeechAddressSpace, MirrorsTheSayCommand) {
  std::string error;
  auto cmd = oscToCommand({"/facsrig/say", {oscString("Hi"), oscString("en-gb"), {'i', 150, {}}}}, &error);
  ASSERT_TRUE(cmd) << error;
  EXPECT_EQ(cmd->dump(), R"({"cmd":"say","rate":150,"text":"Hi","voice":"en-gb"})");
  cmd = oscToCommand({"/facsrig/say/stop", {}}, &error);
  ASSERT_TRUE(cmd) << error;
  EXPECT_EQ(cmd->dump(), R"({"cmd":"say","stop":true})");
  EXPECT_FALSE(oscToCommand({"/facsrig/say/stop", {oscString("now")}}, &error));
  EXPECT_FALSE(oscToCommand({"/facsrig/say", {oscString("a"), oscString("b"), oscFloat(1), oscFloat(2)}}, &error));
}

}  // namespace
}  // namespace facsrig
