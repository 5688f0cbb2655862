// The UDP API end to end: a real RigRuntime on a loopback socket.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <thread>

#include "runtime/rig_runtime.hpp"
#include "support/openfacs_messages.hpp"
#include "udp_client.hpp"

using namespace facsrig;
using namespace facsrig::core;
using namespace facsrig::runtime;
using namespace facsrig::net;
using nlohmann::json;

namespace {


struct UdpFixture : ::testing::Test {
  std::unique_ptr<RigRuntime> rig;
  std::unique_ptr<test::UdpClient> client;

  void SetUp() override {
    setLogSink([](LogLevel, std::string_view) {});
    RuntimeOptions o;
    o.controller = ControllerConfig{60, 5, 0.1};
    o.listen = Endpoint{"127.0.0.1", 0};
    o.idle = false;
    rig = std::make_unique<RigRuntime>(o, RigProfile::permissive());
    std::string error;
    ASSERT_TRUE(rig->open(&error)) << error;
    rig->start();
    client = std::make_unique<test::UdpClient>(rig->port());
  }
  void TearDown() override {
    rig->stop();
    setLogSink(nullptr);
  }
  // Polls `get` until `pred` holds (or 3 s pass); returns the last reply.
  template <class Pred>
  json waitFor(Pred pred) {
    json r;
    for (int i = 0; i < 600; ++i) {
      r = request(R"({"cmd":"get"})");
      if (pred(r)) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return r;
  }
  json request(const std::string& d) {
    auto r = client->request(d);
    EXPECT_TRUE(r) << "no reply to " << d;
    return r ? json::parse(*r) : json();
  }
};

}  // namespace

TEST_F(UdpFixture, OpenFacsSurpriseSetsTargetsAndFollowsDynamics) {
  ASSERT_EQ(request(R"({"cmd":"set","aus":{"AU12":4,"AU45":2},"speed":1})")["ok"], true);
  ASSERT_EQ(waitFor([](const json& r) { return r["current"].contains("AU12L"); })["current"]["AU12L"], 4.0);
  ASSERT_TRUE(client->send(test::kOpenFacsSurprise));
  EXPECT_FALSE(client->receive(200)) << "OpenFACS messages get no reply";

  // The message is applied between two ticks; each later tick covers 5 % of
  // the remaining distance, so current = 3 (1 - 0.95^n) for a whole n.
  json first = waitFor([](const json& r) { return r["target"].contains("AU26"); });
  const json expectTargets = {{"AU1L", 3.0}, {"AU1R", 3.0}, {"AU2L", 3.0}, {"AU2R", 3.0},
                              {"AU5L", 3.0}, {"AU5R", 3.0}, {"AU26", 3.0}};
  EXPECT_EQ(first["target"], expectTargets);

  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  json later = request(R"({"cmd":"get"})");
  EXPECT_EQ(later["target"], expectTargets);
  EXPECT_GT(later["tick"].get<int>(), first["tick"].get<int>());
  const double c = later["current"]["AU26"].get<double>();
  const double n = std::log(1.0 - c / 3.0) / std::log(0.95);
  EXPECT_NEAR(n, std::round(n), 0.01) << "current " << c << " is not on the speed-0.05 curve";
  EXPECT_GT(n, 5);
  EXPECT_EQ(later["current"]["AU1L"], later["current"]["AU26"]);
  // AU12 and AU45 were zeroed and decay toward 0 at the same speed.
  ASSERT_TRUE(later["current"].contains("AU12L")) << later.dump();
  EXPECT_NEAR(later["current"]["AU12L"].get<double>(), 4.0 * std::pow(0.95, std::round(n)), 2e-4);
  EXPECT_FALSE(later["target"].contains("AU12L"));
}

TEST_F(UdpFixture, ExtendedCommandsReplyToTheSender) {
  json r = request(R"({"cmd":"set","aus":{"AU6L":"B"},"merge":true,"id":"abc"})");
  EXPECT_EQ(r["ok"], true);
  EXPECT_EQ(r["id"], "abc");
  json bad = request(R"({"cmd":"set","aus":{"AU6L":9},"id":"x"})");
  EXPECT_EQ(bad["ok"], false);
  EXPECT_EQ(bad["id"], "x");
  EXPECT_EQ(bad["error"], "/aus/AU6L: intensity out of range 0-5: 9");
  json idle = request(R"({"cmd":"idle","blink":true})");
  EXPECT_EQ(idle["idle"]["blink"], true);
  EXPECT_EQ(request(R"({"cmd":"get"})")["idle"]["blink"], true);
}

TEST_F(UdpFixture, BurstOfDatagramsLeavesItResponsive) {
  // 100,000 datagrams as fast as loopback takes them: valid, invalid and commands.
  const std::vector<std::string> mix{R"({"AU12": 1, "Speed": 0.5})", "garbage", R"({"AU4": 9})",
                                     R"({"cmd":"set","aus":{"AU1":2},"merge":true})", R"({"AU26": 2, "Speed": 1})"};
  for (int i = 0; i < 100000; ++i) client->send(mix[std::size_t(i) % mix.size()]);
  // Still answering while it digests the burst.
  json during = request(R"({"cmd":"get","id":"during"})");
  EXPECT_EQ(during["ok"], true);
  // Wait until the burst has been consumed (the datagram count stops rising).
  std::uint64_t seen = 0;
  for (int i = 0; i < 200; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    const std::uint64_t now = rig->apiStats().datagrams;
    if (now == seen) break;
    seen = now;
  }
  client->drain();
  ASSERT_TRUE(client->send(R"({"AU15": 3, "AU9": 2, "Speed": 1})"));
  json after = waitFor([](const json& r) { return r["target"].contains("AU15L"); });
  EXPECT_EQ(after["target"], json({{"AU15L", 3.0}, {"AU15R", 3.0}, {"AU9L", 2.0}, {"AU9R", 2.0}}));
  const ApiStats s = rig->apiStats();
  EXPECT_GT(s.legacyRejected, 0u);
  EXPECT_GT(s.legacyApplied, 0u);
  EXPECT_GT(rig->latest().tick, 0u);
}

TEST(Endpoint, Parsing) {
  std::string e;
  auto a = parseEndpoint("127.0.0.1:5000", &e);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->host, "127.0.0.1");
  EXPECT_EQ(a->port, 5000);
  auto b = parseEndpoint("[::1]:6000", &e);
  ASSERT_TRUE(b);
  EXPECT_EQ(b->host, "::1");
  EXPECT_EQ(parseEndpoint(":7000", &e)->host, "127.0.0.1");
  EXPECT_FALSE(parseEndpoint("localhost", &e));
  EXPECT_FALSE(parseEndpoint("1.2.3.4:99999", &e));
  EXPECT_FALSE(parseEndpoint("1.2.3.4:http", &e));
  EXPECT_TRUE(isLoopback("127.0.0.1"));
  EXPECT_TRUE(isLoopback("127.1.2.3"));
  EXPECT_TRUE(isLoopback("::1"));
  EXPECT_FALSE(isLoopback("0.0.0.0"));
  EXPECT_FALSE(isLoopback("192.168.1.2"));
}

TEST(UdpServerErrors, BindFailureIsReported) {
  UdpServer a, b;
  std::string e;
  ASSERT_TRUE(a.open(Endpoint{"127.0.0.1", 0}, &e)) << e;
  EXPECT_FALSE(b.open(Endpoint{"127.0.0.1", a.port()}, &e));
  EXPECT_NE(e.find("cannot bind 127.0.0.1:"), std::string::npos) << e;
  EXPECT_FALSE(b.open(Endpoint{"no.such.host.invalid", 1}, &e));
}
