#include "core/api.hpp"
#include "support/openfacs_messages.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using namespace facsrig;
using namespace facsrig::core;
using nlohmann::json;

namespace {

struct ApiFixture : ::testing::Test {
  AuController controller{ControllerConfig{60, 1, 0.1}};
  Api api{controller};
  ApiFixture() {
    controller.idle().setAllEnabled(false);
    setLogSink([](LogLevel, std::string_view) {});
  }
  ~ApiFixture() override { setLogSink(nullptr); }

  json call(const std::string& text) {
    auto r = api.handle(text);
    EXPECT_TRUE(r) << "no reply to " << text;
    return r ? json::parse(*r) : json();
  }
  double target(const char* name) { return controller.target(*channelByName(name)); }
  std::vector<double> targets() {
    std::vector<double> t;
    for (ChannelId c = 0; c < channelCount(); ++c) t.push_back(controller.target(c));
    return t;
  }
};

}  // namespace

TEST_F(ApiFixture, OpenFacsDatagramReplacesTheExpressionWithoutReply) {
  api.handle(R"({"cmd":"set","aus":{"AU12":4,"AU45":2},"speed":1})");
  EXPECT_FALSE(api.handle(test::kOpenFacsSurprise));
  for (const char* au : {"AU1L", "AU1R", "AU2L", "AU2R", "AU5L", "AU5R", "AU26"}) EXPECT_EQ(target(au), 3.0) << au;
  EXPECT_EQ(target("AU12L"), 0.0);
  EXPECT_EQ(target("AU45"), 0.0);
  EXPECT_EQ(api.stats().legacyApplied, 1u);
  controller.tick();
  EXPECT_NEAR(controller.current(*channelByName("AU26")), 3.0 * 0.05, 1e-12);
}

TEST_F(ApiFixture, OpenFacsAcceptsRealsAndMissingSpeed) {
  EXPECT_FALSE(api.handle(R"({"AU12": 2.5})"));
  EXPECT_EQ(target("AU12R"), 2.5);
  EXPECT_EQ(api.stats().legacyApplied, 1u);
}

TEST_F(ApiFixture, SetMergeKeepsOthersReplaceZeroesThem) {
  EXPECT_EQ(call(R"({"cmd":"set","aus":{"AU12":3,"AU6L":"B"},"speed":0.2})")["ok"], true);
  EXPECT_EQ(target("AU6L"), 2.0);
  EXPECT_EQ(target("AU6R"), 0.0);
  EXPECT_EQ(call(R"({"cmd":"set","aus":{"AU1":1},"merge":true})")["ok"], true);
  EXPECT_EQ(target("AU12L"), 3.0);
  EXPECT_EQ(target("AU1L"), 1.0);
  EXPECT_EQ(call(R"({"cmd":"set","aus":{"AU4":1}})")["ok"], true);
  EXPECT_EQ(target("AU12L"), 0.0);
  EXPECT_EQ(target("AU4R"), 1.0);
}

TEST_F(ApiFixture, GetReportsNonZeroOrAll) {
  call(R"({"cmd":"set","aus":{"AU26":3},"speed":1})");
  controller.tick();
  json r = call(R"({"cmd":"get","id":"q1"})");
  EXPECT_EQ(r["ok"], true);
  EXPECT_EQ(r["id"], "q1");
  EXPECT_EQ(r["tick"], 1);
  EXPECT_EQ(r["target"], json({{"AU26", 3.0}}));
  EXPECT_EQ(r["current"], json({{"AU26", 3.0}}));
  EXPECT_EQ(r["idle"], json({{"blink", false}, {"mouth", false}, {"eyelids", false}, {"neck", false}}));
  json all = call(R"({"cmd":"get","all":true,"id":7})");
  EXPECT_EQ(all["id"], 7);
  EXPECT_EQ(all["target"].size(), channelCount());
  EXPECT_LE(api.handle(R"({"cmd":"get","all":true})")->size(), kMaxReply);
}

TEST_F(ApiFixture, IdleAndReset) {
  json r = call(R"({"cmd":"idle","blink":true,"neck":true})");
  EXPECT_EQ(r["idle"]["blink"], true);
  EXPECT_EQ(r["idle"]["mouth"], false);
  EXPECT_TRUE(controller.idle().enabled(IdleBehaviour::Neck));
  call(R"({"cmd":"idle","all":false})");
  EXPECT_FALSE(controller.idle().enabled(IdleBehaviour::Blink));
  call(R"({"cmd":"set","aus":{"AU9":4},"speed":1})");
  EXPECT_EQ(call(R"({"cmd":"reset","speed":1})")["ok"], true);
  EXPECT_EQ(target("AU9L"), 0.0);
}

TEST_F(ApiFixture, EnvelopeViaSet) {
  json r = call(R"({"cmd":"set","aus":{"AU12":4},"onset":0.5,"apex":1.0,"offset":0.5,"easing":"linear"})");
  ASSERT_EQ(r["ok"], true) << r;
  for (int i = 0; i < 30; ++i) controller.tick();
  EXPECT_DOUBLE_EQ(controller.current(*channelByName("AU12L")), 4.0);
  EXPECT_EQ(call(R"({"cmd":"set","aus":{"AU12":4},"onset":0.5,"speed":0.1})")["ok"], false);
  EXPECT_EQ(call(R"({"cmd":"set","aus":{"AU12":4},"onset":-1})")["ok"], false);
  EXPECT_EQ(call(R"({"cmd":"set","aus":{"AU12":4},"easing":"bounce"})")["ok"], false);
}

TEST_F(ApiFixture, BadCommandsChangeNothingAndSayWhy) {
  call(R"({"cmd":"set","aus":{"AU1":2},"speed":1})");
  const auto before = targets();
  const std::vector<std::pair<std::string, std::string>> cases{
      {R"({"cmd":"set","aus":{"AU1":3,"AU3":1}})", "/aus/AU3: unknown AU \"AU3\""},
      {R"({"cmd":"set","aus":{"AU1":3,"AU2":7}})", "/aus/AU2: intensity out of range 0-5: 7"},
      {R"({"cmd":"set","aus":{"AU1":3,"AU2":"F"}})", "/aus/AU2: intensity must be a number 0-5 or a letter A-E, got \"F\""},
      {R"({"cmd":"set","aus":{"AU1":3,"AU2":null}})", "/aus/AU2: intensity must be a number 0-5 or a letter A-E, got null"},
      {R"({"cmd":"set","aus":{"AU1":3},"speed":2})", "/speed: speed must be a number in [0, 1], got 2"},
      {R"({"cmd":"set","aus":{"AU1":3},"speed":"fast"})", "/speed: speed must be a number in [0, 1]"},
      {R"({"cmd":"set","aus":{"AU1":3},"merge":1})", "/merge: must be true or false"},
      {R"({"cmd":"set","aus":{"AU1":3},"colour":"red"})", "/colour: unknown key for \"set\""},
      {R"({"cmd":"set","aus":[1,2]})", "/aus: must be an object of AU intensities"},
      {R"({"cmd":"set"})", "/aus: missing"},
      {R"({"cmd":"dance"})", "/cmd: unknown command \"dance\""},
      {R"({"cmd":5})", "/cmd: must be a string"},
      {R"({"cmd":"get","all":"yes"})", "/all: must be true or false"},
      {R"({"cmd":"idle","blink":true,"neck":"no"})", "/neck: must be true or false"},
  };
  for (const auto& [request, error] : cases) {
    json r = call(request);
    EXPECT_EQ(r["ok"], false) << request;
    EXPECT_EQ(r["error"], error) << request;
    EXPECT_EQ(targets(), before) << request;
  }
  EXPECT_TRUE(controller.idle().enabled(IdleBehaviour::Blink) == false);  // the bad idle changed nothing
  EXPECT_EQ(api.stats().commandsFailed, cases.size());
  // A number too large for a double is refused by the parser, silently for a datagram without a readable cmd.
  EXPECT_FALSE(api.handle(R"({"cmd":"set","aus":{"AU1":1e999}})"));
  EXPECT_EQ(targets(), before);
}

TEST_F(ApiFixture, BadIdIsRefused) {
  json r = call(R"({"cmd":"get","id":{"a":1}})");
  EXPECT_EQ(r["ok"], false);
  EXPECT_FALSE(r.contains("id"));
}

TEST_F(ApiFixture, BadLegacyMessagesAreCountedNotApplied) {
  api.handle(R"({"AU1": 2, "Speed": 1})");
  const auto before = targets();
  const std::vector<std::string> bad{
      "not json",
      "{\"AU1\": 3",
      "[1, 2, 3]",
      "42",
      "",
      R"({"AU1": 3, "AU99": 1})",
      R"({"AU1": 3, "Speed": 1.5})",
      R"({"AU1": 3, "Speed": "x"})",
      R"({"AU1": 6})",
      R"({"AU1": -1})",
      R"({"AU1": true})",
      R"({"AU1": 1e400})",
      R"({"AU1": 3, "Colour": 1})",
      std::string("{\"AU1\": 3, \"x\xff\": 1}"),
      std::string("{\"AU1\": 3}\0", 12),
      std::string(70000, ' ') + "{}",
  };
  for (const auto& d : bad) {
    EXPECT_FALSE(api.handle(d)) << d.substr(0, 40);
    EXPECT_EQ(targets(), before) << d.substr(0, 40);
  }
  EXPECT_EQ(api.stats().legacyRejected, bad.size());
  EXPECT_EQ(api.stats().legacyApplied, 1u);
}

TEST_F(ApiFixture, UnsupportedAuIsRefusedForThisFace) {
  std::vector<bool> sup(channelCount(), false);
  const auto ids = resolveAuKey("AU12").value();
  for (ChannelId c : ids) sup[c] = true;
  controller.setSupported(sup);
  json r = call(R"({"cmd":"set","aus":{"AU12":3,"AU27":2}})");
  EXPECT_EQ(r["ok"], false);
  EXPECT_EQ(r["error"], "AU27 is not supported by this face");
  EXPECT_EQ(target("AU12L"), 0.0);
  EXPECT_EQ(call(R"({"cmd":"set","aus":{"AU12":3}})")["ok"], true);
}

TEST_F(ApiFixture, HelpListsCommands) {
  json r = call(R"({"cmd":"help"})");
  EXPECT_EQ(r["ok"], true);
  EXPECT_NE(std::find(r["commands"].begin(), r["commands"].end(), "set"), r["commands"].end());
}

TEST_F(ApiFixture, LaterIssuesCanAddCommands) {
  api.addCommand("echo", {"text"}, [](const json& m) { return json{{"text", m.value("text", "")}}; });
  EXPECT_EQ(call(R"({"cmd":"echo","text":"hi"})")["text"], "hi");
  EXPECT_EQ(call(R"({"cmd":"echo","nope":1})")["ok"], false);
}

TEST_F(ApiFixture, PresetsScaleByIntensity) {
  json r = call(R"({"cmd":"preset","name":"surprise","intensity":3,"id":"p"})");
  ASSERT_EQ(r["ok"], true) << r;
  EXPECT_EQ(r["preset"], "surprise");
  EXPECT_DOUBLE_EQ(target("AU1L"), 3.0);
  EXPECT_DOUBLE_EQ(target("AU5R"), 2.0 * 3.0 / 5.0);  // 5B scaled
  EXPECT_DOUBLE_EQ(target("AU26"), 3.0);
  call(R"({"cmd":"preset","name":"contempt"})");
  EXPECT_DOUBLE_EQ(target("AU12R"), 1.0);
  EXPECT_DOUBLE_EQ(target("AU12L"), 0.0);
  EXPECT_DOUBLE_EQ(target("AU1L"), 0.0);  // a preset replaces unless merge
  call(R"({"cmd":"preset","name":"openfacs-happiness","merge":true})");
  EXPECT_DOUBLE_EQ(target("AU12R"), 3.0);
  EXPECT_DOUBLE_EQ(target("AU25"), 5.0);
  EXPECT_EQ(call(R"({"cmd":"preset","name":"glee"})")["error"], "/name: unknown preset \"glee\"");
  EXPECT_EQ(call(R"({"cmd":"preset","name":"fear","intensity":9})")["ok"], false);
  EXPECT_GE(call(R"({"cmd":"presets"})")["presets"].size(), 10u);
}

// The caller of a datagram owns what it changes, and a deferred reply goes
// back along the caller's route with the request's id, once.
TEST_F(ApiFixture, TheCallerOwnsItsChangesAndGetsItsDeferredReply) {
  Api::Responder pending;
  api.addCommand("later", {}, [this, &pending](const json&) {
    pending = api.deferReply();
    return json{{"ignored", true}};
  });
  std::vector<std::string> routed;
  const Api::LaterRoute route = [&routed] { return [&routed](std::string reply) { routed.push_back(std::move(reply)); }; };
  const SourceId panel = 7;

  const auto set = api.handle(R"({"cmd":"set","aus":{"AU12":3}})", {panel, &route});
  ASSERT_TRUE(set);
  EXPECT_EQ(json::parse(*set)["ok"], true) << *set;
  const auto au12 = channelByName("AU12L"), au6 = channelByName("AU6L");
  ASSERT_TRUE(au12 && au6);
  EXPECT_EQ(controller.owner(*au12), panel);
  call(R"({"cmd":"set","aus":{"AU6":2}})");
  EXPECT_EQ(controller.owner(*au6), kApiSource);  // the API's again after the caller's datagram

  const auto now = api.handle(R"({"cmd":"later","id":42})", {panel, &route});
  EXPECT_FALSE(now);  // the reply is deferred: nothing to send yet
  ASSERT_TRUE(pending);
  EXPECT_TRUE(routed.empty());
  pending(json{{"done", true}});
  ASSERT_EQ(routed.size(), 1u);
  const json r = json::parse(routed[0]);
  EXPECT_EQ(r["ok"], true);
  EXPECT_EQ(r["id"], 42);
  EXPECT_EQ(r["done"], true);
  EXPECT_FALSE(r.contains("ignored"));

  // Without a route the deferred reply is dropped, and nothing else breaks.
  pending = nullptr;
  EXPECT_FALSE(api.handle(R"({"cmd":"later"})"));
  ASSERT_TRUE(pending);
  pending(json{{"error", "too late"}});
  EXPECT_EQ(routed.size(), 1u);
  EXPECT_EQ(api.stats().commandsFailed, 1u);
}
