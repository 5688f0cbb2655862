// Issue 15: the UDP service cannot be stalled or abused. Real sockets, no
// timing assertions: what is checked is behaviour (what is answered, what is
// refused, in which order), the figures are in bench/udp_flood_bench.cpp.
#include <gtest/gtest.h>
#include <ifaddrs.h>

#include <atomic>
#include <nlohmann/json.hpp>
#include <thread>

#include "runtime/rig_runtime.hpp"
#include "udp_client.hpp"
#include "net/udp_server.hpp"

using namespace facsrig;
using namespace facsrig::core;
using namespace facsrig::runtime;
using namespace facsrig::net;
using nlohmann::json;

namespace {

// A datagram as costly as the hostile pass sent: a preset with 64 KB of nesting.
std::string nestedPreset() {
  std::string d = R"({"cmd":"preset","name":"openfacs-surprise","intensity":)";
  const std::size_t depth = (65400 - d.size() - 1) / 2;  // 64 KB: the largest UDP payload is 65,507 bytes
  return d + std::string(depth, '[') + std::string(depth, ']') + "}";
}

// A local address that is not loopback (the machine's own interface), if any.
std::optional<std::string> nonLoopbackAddress() {
  ifaddrs* list = nullptr;
  if (getifaddrs(&list) != 0) return std::nullopt;
  std::optional<std::string> found;
  for (ifaddrs* a = list; a && !found; a = a->ifa_next) {
    if (!a->ifa_addr || a->ifa_addr->sa_family != AF_INET) continue;
    char text[INET_ADDRSTRLEN];
    inet_ntop(AF_INET, &reinterpret_cast<sockaddr_in*>(a->ifa_addr)->sin_addr, text, sizeof text);
    if (!isLoopback(text)) found = text;
  }
  freeifaddrs(list);
  return found;
}

}  // namespace

TEST(UdpHardening, TheWaitReachesItsDeadlineWithoutRoundingToZero) {
  using namespace std::chrono;
  // 0.3 ms before a 1000 Hz tick: the old millisecond wait was 0 and spun.
  const timespec a = timeoutFor(microseconds(300));
  EXPECT_EQ(a.tv_sec, 0);
  EXPECT_EQ(a.tv_nsec, 300000);
  const timespec b = timeoutFor(milliseconds(1500));
  EXPECT_EQ(b.tv_sec, 1);
  EXPECT_EQ(b.tv_nsec, 500000000);
  const timespec past = timeoutFor(nanoseconds(-5));
  EXPECT_EQ(past.tv_sec, 0);
  EXPECT_EQ(past.tv_nsec, 0);
}

TEST(UdpHardening, Ipv4MappedLoopbackIsLoopback) {
  EXPECT_TRUE(isLoopback("::ffff:127.0.0.1"));
  EXPECT_TRUE(isLoopback("::ffff:127.1.2.3"));
  EXPECT_TRUE(isLoopback("::1"));
  EXPECT_TRUE(isLoopback("127.0.0.1"));
  EXPECT_TRUE(isLoopback("localhost"));
  EXPECT_FALSE(isLoopback("::ffff:10.0.0.1"));
  EXPECT_FALSE(isLoopback("0.0.0.0"));
  EXPECT_FALSE(isLoopback("::"));
}

TEST(UdpHardening, TheDrainStopsAtItsDeadline) {
  UdpServer server;
  std::string error;
  ASSERT_TRUE(server.open(Endpoint{"127.0.0.1", 0}, &error)) << error;
  test::UdpClient client(server.port());
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(client.send(R"({"AU12":1})"));
  ASSERT_TRUE(server.waitUntil(UdpServer::Clock::now() + std::chrono::seconds(5)));
  std::size_t seen = 0;
  const auto handler = [&](std::string_view) -> std::optional<std::string> {
    ++seen;
    return std::nullopt;
  };
  // A deadline already past: one datagram (progress), then back to the tick.
  EXPECT_EQ(server.poll(handler, UdpServer::Clock::now()), 1u);
  EXPECT_EQ(server.poll(handler, UdpServer::Clock::now() + std::chrono::hours(1)), 9u);
  EXPECT_EQ(seen, 10u);
}

TEST(UdpHardening, RepliesOffLoopbackAreAtMostThreeTimesTheRequest) {
  const std::string big(2000, 'r');
  EXPECT_EQ(limitReply(big, 10, true).value(), big);      // this host: anything
  EXPECT_EQ(limitReply(big, 700, false).value(), big);    // 3 x 700 >= 2000
  EXPECT_EQ(limitReply(big, 100, false).value(),
            R"({"ok":false,"error":"reply withheld: larger than 3x the request; pad it"})");
  EXPECT_FALSE(limitReply(big, 20, false));               // not even the notice fits
}

TEST(UdpHardening, AGetAllFromAnotherAddressIsWithheldUnlessPadded) {
  const auto address = nonLoopbackAddress();
  if (!address) GTEST_SKIP() << "no non-loopback interface";
  setLogSink([](LogLevel, std::string_view) {});
  RuntimeOptions o;
  o.listen = Endpoint{"0.0.0.0", 0};
  o.idle = false;
  RigRuntime rig(o, RigProfile::permissive());
  std::string error;
  ASSERT_TRUE(rig.open(&error)) << error;
  rig.start();
  int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(rig.port());
  inet_pton(AF_INET, address->c_str(), &to.sin_addr);
  auto ask = [&](const std::string& d) -> std::optional<std::string> {
    for (int attempt = 0; attempt < 5; ++attempt) {
      ::sendto(fd, d.data(), d.size(), 0, reinterpret_cast<sockaddr*>(&to), sizeof to);
      pollfd p{fd, POLLIN, 0};
      if (::poll(&p, 1, 1000) > 0) {
        std::string buf(70000, '\0');
        buf.resize(std::size_t(::recv(fd, buf.data(), buf.size(), 0)));
        return buf;
      }
    }
    return std::nullopt;
  };
  const std::string small = R"({"cmd":"get","all":true,"id":1})";
  auto r = ask(small + std::string(2, ' '));  // 34 bytes: the 3 KB reply would amplify 90x
  ASSERT_TRUE(r);
  EXPECT_EQ(*r, R"({"ok":false,"error":"reply withheld: larger than 3x the request; pad it"})");
  auto padded = ask(R"({"cmd":"get","all":true,"pad":")" + std::string(1500, '.') + "\"}");
  ASSERT_TRUE(padded);
  EXPECT_EQ(json::parse(*padded)["ok"], true);
  ::close(fd);
  rig.stop();
  setLogSink(nullptr);
}

// 64 KB nested presets as fast as one thread can send them: the rig keeps
// ticking and answers every `get`, and each flood datagram is refused.
TEST(UdpHardening, AFloodOfCostlyDatagramsDoesNotStopTheEngine) {
  setLogSink([](LogLevel, std::string_view) {});
  RuntimeOptions o;
  o.listen = Endpoint{"127.0.0.1", 0};
  o.idle = false;
  RigRuntime rig(o, RigProfile::permissive());
  std::string error;
  ASSERT_TRUE(rig.open(&error)) << error;
  rig.start();
  std::atomic<bool> flooding{true};
  std::thread flooder([&] {
    test::UdpClient f(rig.port());
    const std::string d = nestedPreset();
    while (flooding) f.send(d);
  });
  test::UdpClient client(rig.port());
  std::uint64_t firstTick = 0, lastTick = 0;
  for (int i = 0; i < 20; ++i) {
    auto r = client.requestWithId(R"({"cmd":"get"})", i);
    ASSERT_TRUE(r) << "get " << i << " unanswered under the flood";
    lastTick = json::parse(*r)["tick"].get<std::uint64_t>();
    if (i == 0) firstTick = lastTick;
    rig.waitForTickAfter(lastTick, 2000);
  }
  flooding = false;
  flooder.join();
  rig.stop();
  setLogSink(nullptr);
  EXPECT_GE(lastTick, firstTick + 19);  // a tick (at least) between consecutive gets
  EXPECT_GT(rig.apiStats().legacyRejected, 0u);
}
