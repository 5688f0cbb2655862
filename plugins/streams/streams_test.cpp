// The shared stream helpers: the OSC codec against liblo-built packets and
// hostile bytes, the endpoint option, senders and the silence watchdog, and
// the head pose <-> AU51-56 conversion.
#include <gtest/gtest.h>
#include <arpa/inet.h>
#include <lo/lo.h>

#include <cstring>

#include "core/au_catalog.hpp"
#include "plugins/streams/head_pose.hpp"
#include "plugins/streams/osc_codec.hpp"
#include "plugins/streams/stream_endpoint.hpp"
#include "runtime/rig_runtime.hpp"
#include "plugins/streams/stream_sources.hpp"
#include "support/plugin_rig.hpp"

namespace facsrig {
using namespace facsrig::core;
using namespace facsrig::plugins::streams;
using namespace facsrig::runtime;
namespace {

std::string loPacket(lo_message m, const char* path) {
  std::size_t size = 0;
  void* data = lo_message_serialise(m, path, nullptr, &size);
  std::string out(static_cast<const char*>(data), size);
  free(data);
  lo_message_free(m);
  return out;
}

TEST(OscCodec, DecodesWhatLibloEncodes) {
  lo_message m = lo_message_new();
  lo_message_add_float(m, 2.5f);
  lo_message_add_int32(m, 7);
  lo_message_add_string(m, "AU12");
  lo_message_add_double(m, 0.25);
  lo_message_add_true(m);
  std::vector<OscMessage> out;
  std::string error;
  ASSERT_TRUE(decodeOsc(loPacket(m, "/facsrig/x"), out, &error)) << error;
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].path, "/facsrig/x");
  ASSERT_EQ(out[0].args.size(), 5u);
  EXPECT_EQ(out[0].args[0].number, 2.5);
  EXPECT_EQ(out[0].args[1].number, 7);
  EXPECT_EQ(out[0].args[2].text, "AU12");
  EXPECT_EQ(out[0].args[3].number, 0.25);
  EXPECT_TRUE(out[0].args[4].isBool());
}

TEST(OscCodec, BundlesRoundTripAndNest) {
  const std::string inner = encodeOscBundle({{"/a", {oscFloat(1)}}, {"/b", {oscString("x")}}});
  std::string outer = encodeOscBundle({{"/c", {oscInt(3)}}});
  const std::uint32_t n = htonl(std::uint32_t(inner.size()));
  outer.append(reinterpret_cast<const char*>(&n), 4);
  outer += inner;
  std::vector<OscMessage> out;
  std::string error;
  ASSERT_TRUE(decodeOsc(outer, out, &error)) << error;
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].path, "/c");
  EXPECT_EQ(out[2].args[0].text, "x");
}

TEST(OscCodec, RefusesHostileBytesWhole) {
  std::vector<OscMessage> out;
  std::string error;
  const std::string good = encodeOscBundle({{"/a", {oscFloat(1)}}, {"/b", {oscFloat(2)}}});
  std::string badSize = good;
  badSize[19] = char(0x7f);  // first element's size points past the end
  EXPECT_FALSE(decodeOsc(badSize, out, &error));
  EXPECT_NE(error.find("bad size"), std::string::npos) << error;
  EXPECT_TRUE(out.empty());
  EXPECT_FALSE(decodeOsc(good.substr(0, good.size() - 4), out, &error));  // cut short
  EXPECT_FALSE(decodeOsc(std::string("hello world!"), out, &error));
  EXPECT_FALSE(decodeOsc(std::string(), out, &error));
  EXPECT_FALSE(decodeOsc(std::string("/a\0\0,b\0\0\0\0\0\4abcd", 16), out, &error));  // blob: unsupported
  // Nesting deeper than the bound.
  std::string deep = encodeOscBundle({{"/a", {}}});
  for (int k = 0; k < 6; ++k) {
    std::string wrap = encodeOscBundle({});
    const std::uint32_t n = htonl(std::uint32_t(deep.size()));
    wrap.append(reinterpret_cast<const char*>(&n), 4);
    deep = wrap + deep;
  }
  EXPECT_FALSE(decodeOsc(deep, out, &error));
  EXPECT_NE(error.find("nested"), std::string::npos) << error;
  // A NaN argument is refused, not applied.
  EXPECT_FALSE(decodeOsc(encodeOsc({"/a", {oscFloat(NAN)}}), out, &error));
}

TEST(StreamEndpoint, LoopbackByDefaultAndClearErrors) {
  std::string error;
  auto e = parseStreamEndpoint("--osc", "9000", &error);
  ASSERT_TRUE(e) << error;
  EXPECT_EQ(e->host, "127.0.0.1");
  EXPECT_EQ(e->port, 9000);
  EXPECT_FALSE(parseStreamEndpoint("--vmc-in", "127.0.0.1:99999", &error));
  EXPECT_NE(error.find("--vmc-in 127.0.0.1:99999"), std::string::npos) << error;
  std::vector<std::string> warnings;
  setLogSink([&](LogLevel, std::string_view m) { warnings.emplace_back(m); });
  EXPECT_TRUE(parseStreamEndpoint("--osc", "0.0.0.0:9000", &error));
  setLogSink(nullptr);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("beyond this machine"), std::string::npos);
}

TEST(StreamSources, NamesSendersAndReleasesTheSilentOnes) {
  setLogSink([](LogLevel, std::string_view) {});
  RigRuntime rig(test::quietRuntimeOptions(), RigProfile::permissive());
  StreamSources sources(rig, "osc");
  AuController& c = rig.controllerForSetup();
  const auto t0 = StreamSources::Clock::now();
  const auto id = sources.heard("127.0.0.1:9000", t0);
  ASSERT_TRUE(id);
  EXPECT_EQ(rig.sourceName(*id), "osc:127.0.0.1:9000");
  const ChannelId au12 = *channelByName("AU12L");
  c.apply(TargetRequest{{{au12, 4.0}}, 1.0, true, *id, std::nullopt});
  sources.releaseSilent(c, t0 + std::chrono::milliseconds(900));
  EXPECT_EQ(c.target(au12), 4.0);  // not silent yet
  sources.releaseSilent(c, t0 + std::chrono::milliseconds(1100));
  EXPECT_EQ(c.target(au12), 0.0);
  EXPECT_EQ(sources.active(), 0u);
  for (std::size_t k = 0; k < StreamSources::kMaxSenders; ++k) EXPECT_TRUE(sources.heard("p" + std::to_string(k), t0));
  EXPECT_FALSE(sources.heard("one too many", t0));
  EXPECT_EQ(sources.refused(), 1u);
  setLogSink(nullptr);
}

TEST(StreamSources, ASenderCyclingPortsNamesABoundedNumberOfSources) {
  setLogSink([](LogLevel, std::string_view) {});
  RigRuntime rig(test::quietRuntimeOptions(), RigProfile::permissive());
  StreamSources sources(rig, "osc");
  AuController& c = rig.controllerForSetup();
  auto t = StreamSources::Clock::now();
  const std::size_t before = rig.sourceCount();
  for (int port = 1; port <= 2000; ++port) {
    ASSERT_TRUE(sources.heard("127.0.0.1:" + std::to_string(port), t));
    t += StreamSources::kSilence;  // each falls silent before the next appears
    sources.releaseSilent(c, t);
  }
  EXPECT_EQ(rig.sourceCount(), before + StreamSources::kMaxNames + 1);  // + "osc:others"
  const auto late = sources.heard("127.0.0.1:4000", t);
  ASSERT_TRUE(late);
  EXPECT_EQ(rig.sourceName(*late), "osc:others");
  EXPECT_EQ(rig.sourceName(*sources.heard("127.0.0.1:1", t)), "osc:127.0.0.1:1");  // named before: keeps its name
  setLogSink(nullptr);
}

TEST(HeadPose, AnglesQuaternionsAndAusAgree) {
  const HeadAngles a{20, -12, 8};
  const HeadAngles b = headAngles(headQuat(a));
  EXPECT_NEAR(b.yaw, a.yaw, 1e-3);
  EXPECT_NEAR(b.pitch, a.pitch, 1e-3);
  EXPECT_NEAR(b.roll, a.roll, 1e-3);
  std::vector<double> v(channelCount(), 0.0);
  for (const AuValue& x : headAus(a)) v[x.channel] = x.value;
  EXPECT_NEAR(v[*channelByName("AU51")], 20.0 / 45 * 5, 1e-9);  // turn left
  EXPECT_NEAR(v[*channelByName("AU54")], 12.0 / 30 * 5, 1e-9);  // down
  EXPECT_EQ(v[*channelByName("AU53")], 0.0);
  const HeadAngles c = headAngles(v);
  EXPECT_NEAR(c.roll, 8, 1e-9);
  // Beyond full scale clamps at 5.
  for (const AuValue& x : headAus({400, 0, 0})) {
    if (x.channel == *channelByName("AU51")) {
      EXPECT_EQ(x.value, 5.0);
    }
  }
}

}  // namespace
}  // namespace facsrig
