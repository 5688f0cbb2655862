// The speech plug-in on a real RigRuntime over real loopback UDP: "say"
// replies with the duration and phoneme count and moves the mouth as the
// source "speech"; "stop" gives the mouth back; bad requests are refused
// with a reason and leave the face alone. Audio uses SDL's dummy driver.
#include "plugins/speech/speech_plugin.hpp"

#include <CLI/CLI.hpp>
#include <gtest/gtest.h>

#include <chrono>
#include <map>
#include <set>
#include <nlohmann/json.hpp>

#include "net/udp_client.hpp"
#include "runtime/rig_runtime.hpp"

namespace facsrig {
using namespace facsrig::core;
using namespace facsrig::plugins::speech;
using namespace facsrig::net;
using namespace facsrig::runtime;
namespace {

using nlohmann::json;

struct Rig {
  std::unique_ptr<Plugin> plugin = makeSpeechPlugin();
  std::unique_ptr<RigRuntime> rig;
  explicit Rig(std::vector<const char*> args) {
    CLI::App app;
    plugin->addOptions(app);
    args.insert(args.begin(), "facsrig");
    app.parse(int(args.size()), args.data());
    RuntimeOptions o;
    o.listen = Endpoint{"127.0.0.1", 0};
    o.idle = false;
    o.controller.seed = 1;
    rig = std::make_unique<RigRuntime>(o, RigProfile::permissive());
    std::string error;
    if (!rig->open(&error)) ADD_FAILURE() << error;
    if (!plugin->attach(*rig, &error)) ADD_FAILURE() << error;
    rig->start();
  }
  ~Rig() {
    rig->stop();
    plugin->detach();
  }
  json ask(const test::UdpClient& c, const std::string& body, long id) {
    auto r = c.requestWithId(body, id, 5000);
    EXPECT_TRUE(r) << body;
    return r ? json::parse(*r) : json{};
  }
  // Waits (generously) until `pred` holds for a published state.
  bool waitFor(const std::function<bool(const FaceState&)>& pred) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    std::uint64_t tick = 0;
    while (std::chrono::steady_clock::now() < end) {
      const FaceState f = rig->waitForTickAfter(tick, 1000);
      if (pred(f)) return true;
      tick = f.tick;
    }
    return false;
  }
};

double mouth(const FaceState& f) { return f.current[*channelByName("AU26")] + f.current[*channelByName("AU24")]; }

TEST(SpeechPlugin, SaysAndStopsOverUdp) {
  Rig r({"--no-speech-audio"});
  test::UdpClient client(r.rig->port());
  const json reply = r.ask(client, R"({"cmd":"say","text":"Bob bought a map and a banana.","voice":"en-us","rate":160})", 1);
  ASSERT_EQ(reply.value("ok", false), true) << reply.dump();
  EXPECT_GT(reply["duration"].get<double>(), 1.0);
  EXPECT_GE(reply["phonemes"].get<int>(), 15);
  EXPECT_EQ(reply["audio"], false);
  EXPECT_TRUE(r.waitFor([](const FaceState& f) { return mouth(f) > 1.0; }));
  const json stopped = r.ask(client, R"({"cmd":"say","stop":true})", 2);
  EXPECT_EQ(stopped["stopped"], true) << stopped.dump();
  EXPECT_TRUE(r.waitFor([](const FaceState& f) { return mouth(f) < 1e-3; }));
  EXPECT_EQ(r.ask(client, R"({"cmd":"say","stop":true})", 3)["stopped"], false);
}

TEST(SpeechPlugin, RefusesBadRequestsAndLeavesTheFaceAlone) {
  Rig r({"--no-speech-audio"});
  test::UdpClient client(r.rig->port());
  const std::pair<const char*, const char*> cases[] = {
      {R"({"cmd":"say","text":"hello","voice":"xx-nope"})", "voice 'xx-nope': not an espeak-ng voice"},
      {R"({"cmd":"say","text":""})", "/text: text is empty"},
      {R"({"cmd":"say"})", "/text: missing"},
      {R"({"cmd":"say","text":5})", "/text: must be a string"},
      {R"({"cmd":"say","text":"hi","rate":20})", "/rate: must be 80-450 words per minute"},
      {R"({"cmd":"say","text":"hi","rate":"fast"})", "/rate: must be whole words per minute"},
      {R"({"cmd":"say","text":"hi","pitch":3})", "unknown key"},
      {R"({"cmd":"say","text":"hi","stop":true})", "give text or stop, not both"},
  };
  long id = 10;
  for (auto [body, want] : cases) {
    const json reply = r.ask(client, body, ++id);
    EXPECT_EQ(reply.value("ok", true), false) << body;
    EXPECT_NE(reply.value("error", "").find(want), std::string::npos) << body << " -> " << reply.dump();
  }
  const json tooLong = r.ask(client, json{{"cmd", "say"}, {"text", std::string(601, 'a')}}.dump(), 99);
  EXPECT_NE(tooLong.value("error", "").find("over the limit of 600"), std::string::npos) << tooLong.dump();
  const FaceState f = r.rig->waitForTickAfter(r.rig->latest().tick + 2, 5000);
  EXPECT_EQ(mouth(f), 0.0);
}

TEST(SpeechPlugin, PlaysThroughTheAudioDeviceWhenThereIsOne) {
  Rig r({});
  test::UdpClient client(r.rig->port());
  const json reply = r.ask(client, R"({"cmd":"say","text":"Good morning."})", 1);
  ASSERT_EQ(reply.value("ok", false), true) << reply.dump();
  EXPECT_EQ(reply["audio"], true);  // SDL_AUDIODRIVER=dummy: a device that consumes in real time
  // The utterance ends by itself and gives the mouth back.
  EXPECT_TRUE(r.waitFor([](const FaceState& f) { return mouth(f) > 0.5; }));
  EXPECT_TRUE(r.waitFor([](const FaceState& f) { return mouth(f) < 1e-3; }));
}

// The longest text at the slowest rate: the most synthesis a say may cost.
std::string longestSay(long id) {
  std::string text;
  while (text.size() + 40 <= 600) text += "Bob bought a map of the bay, mostly. ";
  return json{{"cmd", "say"}, {"text", text}, {"rate", 80}, {"id", id}}.dump();
}

// Replies to `ids`, in any order (a deferred reply can overtake another).
std::map<long, json> repliesTo(const test::UdpClient& c, std::set<long> ids) {
  std::map<long, json> out;
  while (!ids.empty()) {
    auto r = c.receive(10000);
    if (!r) break;
    json j = json::parse(*r);
    if (ids.erase(j.value("id", -1L))) out[j["id"].get<long>()] = j;
  }
  return out;
}

TEST(SpeechPlugin, TicksGoOnWhileALongSayIsSynthesised) {
  Rig r({"--no-speech-audio"});
  test::UdpClient client(r.rig->port());
  const std::uint64_t before = r.rig->latest().tick;
  ASSERT_TRUE(client.send(longestSay(7)));
  // Synthesis is on the plug-in's worker (niced), so the simulation thread
  // keeps ticking meanwhile; on a loaded machine the worker may take a while.
  std::optional<std::string> reply;
  const auto giveUp = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!(reply = client.receive(5)) && std::chrono::steady_clock::now() < giveUp) {}
  const std::uint64_t seen = r.rig->latest().tick;
  ASSERT_TRUE(reply);
  const json j = json::parse(*reply);
  ASSERT_EQ(j.value("ok", false), true) << j.dump();
  EXPECT_GT(j["ticksWhileSynthesising"].get<int>(), 0) << j.dump();
  EXPECT_GT(seen, before) << j.dump();
  EXPECT_GT(j["duration"].get<double>(), 20.0);
}

TEST(SpeechPlugin, ANewSayReplacesTheOneWaitingAndEveryRequestIsAnswered) {
  Rig r({"--no-speech-audio"});
  test::UdpClient client(r.rig->port());
  ASSERT_TRUE(client.send(longestSay(1)));
  ASSERT_TRUE(client.send(R"({"cmd":"say","text":"Mama made me a map.","id":2})"));
  auto replies = repliesTo(client, {1, 2});
  ASSERT_EQ(replies.size(), 2u);
  // The first is answered either way: spoken and then replaced, or refused unspoken.
  if (!replies[1].value("ok", false)) {
    EXPECT_NE(replies[1].value("error", "").find("replaced by a newer say"), std::string::npos) << replies[1].dump();
  }
  ASSERT_EQ(replies[2].value("ok", false), true) << replies[2].dump();
  EXPECT_LT(replies[2]["duration"].get<double>(), 5.0);
  EXPECT_TRUE(r.waitFor([](const FaceState& f) { return mouth(f) > 1.0; }));

  // A stop while synthesising: the say is refused unspoken, the face stays still.
  EXPECT_TRUE(r.waitFor([](const FaceState& f) { return mouth(f) < 1e-3; }));
  ASSERT_TRUE(client.send(longestSay(3)));
  ASSERT_TRUE(client.send(R"({"cmd":"say","stop":true,"id":4})"));
  replies = repliesTo(client, {3, 4});
  ASSERT_EQ(replies.size(), 2u);
  EXPECT_EQ(replies[4]["stopped"], true) << replies[4].dump();
  if (!replies[3].value("ok", false)) {
    EXPECT_NE(replies[3].value("error", "").find("stopped before it was spoken"), std::string::npos) << replies[3].dump();
  }
  EXPECT_TRUE(r.waitFor([](const FaceState& f) { return mouth(f) < 1e-3; }));
}

}  // namespace
}  // namespace facsrig
