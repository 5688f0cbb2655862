// Live Link Face: packets built byte by byte from the published layout, a
// recorded stream (data/smile_recording.hex, made by data/make_recording.py
// with Python's struct) played into a real rig on loopback, hostile packets.
#include <CLI/CLI.hpp>
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <fstream>
#include <mutex>

#include "core/au_catalog.hpp"
#include "plugins/livelink/livelink_packet.hpp"
#include "plugins/livelink/livelink_plugin.hpp"
#include "plugins/streams/stream_test_support.hpp"
#include "../../tests/net/udp_client.hpp"

namespace facsrig {
using namespace facsrig::core;
using namespace facsrig::plugins::livelink;
using namespace facsrig::runtime;
namespace {

void u32(std::string& s, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) s += char((v >> shift) & 0xff);
}

// Byte by byte: version, device id, subject, frame time, count, 61 floats.
std::string handMade(std::uint8_t version = 6, std::uint8_t count = 61, std::uint32_t subjectLength = 7) {
  std::string p(1, char(version));
  u32(p, 4);
  p += "ABCD";
  u32(p, subjectLength);
  p += "Subject";
  u32(p, 1234);                                // frame
  u32(p, std::bit_cast<std::uint32_t>(0.5f));  // subframe
  u32(p, 60);
  u32(p, 1);
  p += char(count);
  for (int k = 0; k < 61; ++k) u32(p, std::bit_cast<std::uint32_t>(k == 23 ? 0.75f : k == 52 ? -0.1f : 0.0f));
  return p;
}

TEST(LiveLinkPacket, ParsesTheHandMadeLayout) {
  LiveLinkFrame f;
  std::string error;
  const std::string p = handMade();
  ASSERT_EQ(p.size(), 1 + 4 + 4 + 4 + 7 + 16 + 1 + 244u);
  ASSERT_TRUE(parseLiveLink(p, f, &error)) << error;
  EXPECT_EQ(f.deviceId, "ABCD");
  EXPECT_EQ(f.subject, "Subject");
  EXPECT_EQ(f.frame, 1234);
  EXPECT_EQ(f.subframe, 0.5f);
  EXPECT_EQ(f.fps, 60);
  EXPECT_EQ(liveLinkNames()[23], "MouthSmileLeft");
  EXPECT_EQ(f.values[23], 0.75f);
  EXPECT_EQ(f.values[kLiveLinkHeadYaw], -0.1f);
  EXPECT_EQ(encodeLiveLink(f), p);  // the encoder writes the same bytes
}

TEST(LiveLinkPacket, RefusesHostilePacketsWithTheByte) {
  LiveLinkFrame f;
  std::string error;
  EXPECT_FALSE(parseLiveLink(handMade(5), f, &error));
  EXPECT_NE(error.find("byte 0: packet version 5"), std::string::npos) << error;
  EXPECT_FALSE(parseLiveLink(handMade(6, 60), f, &error));
  EXPECT_NE(error.find("value count 60"), std::string::npos) << error;
  EXPECT_FALSE(parseLiveLink(handMade(6, 61, 9000), f, &error));
  EXPECT_NE(error.find("byte 9: subject name length 9000"), std::string::npos) << error;
  EXPECT_FALSE(parseLiveLink(handMade(6, 61, 4000000000u), f, &error));
  const std::string p = handMade();
  EXPECT_FALSE(parseLiveLink(p.substr(0, p.size() - 1), f, &error));
  EXPECT_NE(error.find("cut short"), std::string::npos) << error;
  EXPECT_FALSE(parseLiveLink(p + "x", f, &error));
  EXPECT_NE(error.find("unexpected bytes"), std::string::npos) << error;
  std::string nan = p;
  const std::uint32_t bits = std::bit_cast<std::uint32_t>(std::nanf(""));
  for (int k = 0; k < 4; ++k) nan[nan.size() - 4 + k] = char(bits >> (24 - 8 * k));
  EXPECT_FALSE(parseLiveLink(nan, f, &error));
  EXPECT_NE(error.find("RightEyeRoll is not a finite number"), std::string::npos) << error;
  EXPECT_FALSE(parseLiveLink("", f, &error));
  for (std::size_t n = 0; n < p.size(); ++n) EXPECT_FALSE(parseLiveLink(p.substr(0, n), f, &error)) << n;
}

std::vector<std::string> recording() {
  std::ifstream in(std::string(FACSRIG_TEST_DATA) + "/smile_recording.hex");
  std::vector<std::string> packets;
  for (std::string line; std::getline(in, line);) {
    std::string bytes;
    for (std::size_t k = 0; k + 1 < line.size(); k += 2) bytes += char(std::stoi(line.substr(k, 2), nullptr, 16));
    packets.push_back(bytes);
  }
  return packets;
}

TEST(LiveLinkStream, ARecordedStreamGivesTheExpectedAus) {
  std::mutex m;
  std::vector<std::string> warnings;
  setLogSink([&](LogLevel level, std::string_view s) {
    std::lock_guard lock(m);
    if (level == LogLevel::Warn) warnings.emplace_back(s);
  });
  auto plugin = makeLiveLinkPlugin();
  CLI::App app;
  plugin->addOptions(app);
  const char* argv[] = {"facsrig", "--livelink", "127.0.0.1:0"};
  app.parse(3, argv);
  RuntimeOptions o;
  o.udp = false;
  o.idle = false;
  RigRuntime rig(o, RigProfile::permissive());
  std::string error;
  ASSERT_TRUE(plugin->attach(rig, &error)) << error;
  rig.start();
  test::UdpClient phone(test::statusPort(rig, "livelink"));
  const auto packets = recording();
  ASSERT_EQ(packets.size(), 30u);
  phone.send("garbage");
  for (const auto& p : packets) phone.send(p);
  auto target = [&](const char* ch) { return rig.latest().target[*channelByName(ch)]; };
  const bool done = test::waitUntil([&] { return std::abs(target("AU12L") - 4.0) < 0.1; });
  rig.stop();
  plugin->detach();
  setLogSink(nullptr);
  ASSERT_TRUE(done) << target("AU12L");
  EXPECT_NEAR(target("AU12R"), 4.0, 0.1);
  EXPECT_NEAR(target("AU26"), 4.0, 0.1);
  EXPECT_NEAR(target("AU1L"), 2.0, 0.1);
  EXPECT_NEAR(target("AU51"), 0.2 * 180 / M_PI / 45 * 5, 0.01);
  EXPECT_NEAR(target("AU15L"), 0.0, 0.1);
  EXPECT_EQ(rig.sourceName(rig.controllerForSetup().owner(*channelByName("AU26"))).rfind("livelink:127.0.0.1:", 0), 0u);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("packet version 103"), std::string::npos) << warnings[0];  // 'g'
}

}  // namespace
}  // namespace facsrig
