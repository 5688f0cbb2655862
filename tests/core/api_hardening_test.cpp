// Issue 15: hostile datagrams the API must refuse cleanly (each case failed before).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "core/api.hpp"

using namespace facsrig;
using namespace facsrig::core;
using nlohmann::json;

namespace {

struct Hostile : ::testing::Test {
  AuController controller{ControllerConfig{60, 1, 0.1}};
  Api api{controller};
  std::vector<std::string> logged;
  Hostile() {
    setLogSink([this](LogLevel, std::string_view m) { logged.emplace_back(m); });
  }
  ~Hostile() override { setLogSink(nullptr); }
  json call(const std::string& text) {
    auto r = api.handle(text);
    EXPECT_TRUE(r) << "no reply to " << text;
    return r ? json::parse(*r) : json();
  }
  double target(const char* name) { return controller.target(*channelByName(name)); }
};

std::string nested(int depth) { return std::string(std::size_t(depth), '[') + std::string(std::size_t(depth), ']'); }

}  // namespace

TEST_F(Hostile, DuplicateKeysAreRefusedNotLastWins) {
  EXPECT_FALSE(api.handle(R"({"cmd":"get","cmd":"set","aus":{"AU12":5}})"));
  EXPECT_EQ(target("AU12L"), 0.0);
  ASSERT_FALSE(logged.empty());
  EXPECT_EQ(logged.back(), "api: rejected datagram (1 so far): not valid JSON: /cmd: duplicate key \"cmd\"");
  // Inside an object too: the request is refused, nothing applied.
  EXPECT_FALSE(api.handle(R"({"cmd":"set","aus":{"AU12":1,"AU12":5}})"));
  EXPECT_EQ(logged.back(), "api: rejected datagram (2 so far): not valid JSON: /aus/AU12: duplicate key \"AU12\"");
  EXPECT_EQ(target("AU12L"), 0.0);
}

TEST_F(Hostile, NulInCmdIsEscapedNotTruncated) {
  const json r = call(std::string(R"({"cmd":"se\u0000t"})"));
  EXPECT_EQ(r["error"], "/cmd: unknown command \"se\\x00t\"");
}

TEST_F(Hostile, ControlCharactersCannotForgeLogLines) {
  EXPECT_FALSE(api.handle("{\"\\u001b[2J\\nfacsrig: error: FAKE\":1}"));
  ASSERT_EQ(logged.size(), 1u);
  EXPECT_EQ(logged[0].find('\n'), std::string::npos);
  EXPECT_EQ(logged[0].find('\x1b'), std::string::npos);
  EXPECT_NE(logged[0].find("/\\e[2J\\nfacsrig: error: FAK...: unknown AU"), std::string::npos) << logged[0];
  // And any message given to the log directly.
  log(LogLevel::Error, "a\nb\rc\x07");
  EXPECT_EQ(logged.back(), "a\\nb\\rc\\x07");
}

TEST_F(Hostile, IdsOfUpTo64CharactersAreEchoed) {
  for (std::size_t n : {1u, 62u, 63u, 64u}) {
    const std::string id(n, 'x');
    const json r = call(R"({"cmd":"help","id":")" + id + "\"}");
    EXPECT_EQ(r["ok"], true) << n;
    EXPECT_EQ(r["id"], id) << n;
  }
  const json r = call(R"({"cmd":"help","id":")" + std::string(65, 'x') + "\"}");
  EXPECT_EQ(r["ok"], false);
  EXPECT_EQ(r["error"], "/id: must be a string of at most 64 characters or an integer");
}

TEST_F(Hostile, NumericIdsAreEchoedExactlyOrRefused) {
  EXPECT_EQ(call(R"({"cmd":"help","id":-9223372036854775808})")["id"].dump(), "-9223372036854775808");
  EXPECT_EQ(call(R"({"cmd":"help","id":18446744073709551615})")["id"].dump(), "18446744073709551615");
  const json r = call(R"({"cmd":"help","id":)" + std::string(66, '7') + "}");
  EXPECT_EQ(r["ok"], false);
  EXPECT_FALSE(r.contains("id"));
}

TEST_F(Hostile, MinusZeroIsZero) {
  call(R"({"cmd":"set","aus":{"AU12":-0},"speed":-0})");
  EXPECT_FALSE(std::signbit(target("AU12L")));
  const json g = call(R"({"cmd":"get","all":true})");
  EXPECT_EQ(g["target"]["AU12L"].dump(), "0.0");
}

TEST_F(Hostile, PresetWithEasingOnlyIsATimedEnvelope) {
  const json r = call(R"({"cmd":"preset","name":"openfacs-surprise","easing":"ease-in"})");
  EXPECT_EQ(r["ok"], true) << r.dump();
  EXPECT_GT(target("AU26"), 0.0);
}

TEST_F(Hostile, DeepNestingIsRefusedBeforeParsing) {
  // 64 KB of brackets inside a preset: refused by the depth scan, with its place.
  std::string d = R"({"cmd":"preset","name":"x","intensity":)" + nested(30000) + "}";
  d.resize(std::min<std::size_t>(d.size(), kMaxDatagram));
  EXPECT_FALSE(api.handle(d));
  ASSERT_FALSE(logged.empty());
  EXPECT_EQ(logged.back(),
            "api: rejected datagram (1 so far): not valid JSON: line 1, column 47 (byte 47): nested deeper than 8 levels");
  // Commands nest two levels: eight are plenty, and allowed.
  EXPECT_EQ(call(R"({"cmd":"help","pad":"x"})")["ok"], true);
}

TEST_F(Hostile, PadIsAcceptedOnEveryCommand) {
  EXPECT_EQ(call(R"({"cmd":"get","all":true,"pad":")" + std::string(3000, ' ') + "\"}")["ok"], true);
  EXPECT_EQ(call(R"({"cmd":"get","pad":1})")["error"], "/pad: must be a string (its content is ignored)");
}

TEST_F(Hostile, ReplyFieldsAndBeforeReplyHooksRunForEveryReply) {
  int flushed = 0;
  api.addBeforeReply([&] { ++flushed; });
  api.addReplyFields([] { return json{{"recording", "ok"}}; });
  const json ok = call(R"({"cmd":"set","aus":{"AU12":3}})");
  const json bad = call(R"({"cmd":"set"})");
  EXPECT_EQ(flushed, 2);
  EXPECT_EQ(ok["recording"], "ok");
  EXPECT_EQ(bad["recording"], "ok");
  EXPECT_EQ(call(R"({"cmd":"get"})")["recording"], "ok");
}
