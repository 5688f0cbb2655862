// Stream inputs and outputs on a real rig over loopback UDP, at the default
// 60 Hz tick: per input, message-to-target latency (send one packet, wait
// until the controller's target shows it) and burst throughput (messages/s);
// the ARKit solve per frame; the output rates of VMC out and OSC out.
#include <benchmark/benchmark.h>
#include <poll.h>

#include <cmath>
#include <thread>

#include "plugins/streams/arkit_input.hpp"
#include "core/au_catalog.hpp"
#include "plugins/livelink/livelink_packet.hpp"
#include "plugins/livelink/livelink_plugin.hpp"
#include "plugins/osc/osc_plugin.hpp"
#include "plugins/streams/osc_codec.hpp"
#include "runtime/rig_runtime.hpp"
#include "plugins/streams/stream_test_support.hpp"
#include "support/plugin_rig.hpp"
#include "plugins/vmc/vmc_plugin.hpp"
#include "../tests/net/udp_client.hpp"

namespace facsrig {
using namespace facsrig::plugins::streams;
using namespace facsrig::core;
using namespace facsrig::plugins::livelink;
using namespace facsrig::plugins::osc;
using namespace facsrig::runtime;
using namespace facsrig::plugins::vmc;
using namespace facsrig::net;
namespace {

struct StreamRig {
  test::PluginRig plugged;
  RigRuntime* rig = nullptr;
  StreamRig(std::unique_ptr<Plugin> p, std::vector<std::string> args) : plugged(std::move(p)) {
    setLogSink([](LogLevel, std::string_view) {});
    std::string error;
    if (!plugged.start(args, &error)) std::abort();
    rig = &plugged.rig();
  }
  ~StreamRig() {
    plugged.stop();
    setLogSink(nullptr);
  }
  bool waitTarget(ChannelId c, double v) {
    return test::waitUntil([&] { return std::abs(rig->latest().target[c] - v) < 0.01; }, 5000);
  }
};

std::string oscPacket(double v) { return encodeOsc({"/facsrig/au/AU12L", {oscFloat(v), oscFloat(1)}}); }
std::string vmcPacket(double v) {
  return encodeOscBundle({{"/VMC/Ext/Blend/Val", {oscString("MouthSmileLeft"), oscFloat(v / 5)}}, {"/VMC/Ext/Blend/Apply", {}}});
}
std::string liveLinkPacket(double v) {
  LiveLinkFrame f;
  f.deviceId = "bench";
  f.subject = "bench";
  f.values[23] = float(v / 5);  // MouthSmileLeft
  return encodeLiveLink(f);
}

template <std::string (*Packet)(double)>
void latency(benchmark::State& state, std::unique_ptr<Plugin> plugin, const char* option, const char* status) {
  StreamRig s(std::move(plugin), {option, "127.0.0.1:0"});
  test::UdpClient client(test::statusPort(*s.rig, status));
  const ChannelId au12 = *channelByName("AU12L");
  int k = 0;
  for (auto _ : state) {
    const double v = 1.0 + (k++ % 2);
    client.send(Packet(v));
    if (!s.waitTarget(au12, v)) state.SkipWithError("target never reached");
  }
  state.SetItemsProcessed(state.iterations());
}

template <std::string (*Packet)(double)>
void burst(benchmark::State& state, std::unique_ptr<Plugin> plugin, const char* option, const char* status) {
  StreamRig s(std::move(plugin), {option, "127.0.0.1:0"});
  test::UdpClient client(test::statusPort(*s.rig, status));
  const ChannelId au12 = *channelByName("AU12L");
  constexpr int kBurst = 2000;
  int round = 0;
  for (auto _ : state) {
    const double last = 1.0 + (round++ % 2);
    for (int k = 0; k < kBurst - 1; ++k) client.send(Packet(3.0 + (k % 100) / 100.0));
    client.send(Packet(last));
    if (!s.waitTarget(au12, last)) state.SkipWithError("burst never applied");
  }
  state.SetItemsProcessed(state.iterations() * kBurst);
}

void BM_OscLatency(benchmark::State& s) { latency<oscPacket>(s, makeOscPlugin(), "--osc", "osc"); }
void BM_VmcLatency(benchmark::State& s) { latency<vmcPacket>(s, makeVmcPlugin(), "--vmc-in", "vmc-in"); }
void BM_LiveLinkLatency(benchmark::State& s) { latency<liveLinkPacket>(s, makeLiveLinkPlugin(), "--livelink", "livelink"); }
void BM_OscBurst(benchmark::State& s) { burst<oscPacket>(s, makeOscPlugin(), "--osc", "osc"); }
void BM_VmcBurst(benchmark::State& s) { burst<vmcPacket>(s, makeVmcPlugin(), "--vmc-in", "vmc-in"); }
void BM_LiveLinkBurst(benchmark::State& s) { burst<liveLinkPacket>(s, makeLiveLinkPlugin(), "--livelink", "livelink"); }
BENCHMARK(BM_OscLatency)->UseRealTime()->Unit(benchmark::kMillisecond)->Iterations(120);
BENCHMARK(BM_VmcLatency)->UseRealTime()->Unit(benchmark::kMillisecond)->Iterations(120);
BENCHMARK(BM_LiveLinkLatency)->UseRealTime()->Unit(benchmark::kMillisecond)->Iterations(120);
BENCHMARK(BM_OscBurst)->UseRealTime()->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK(BM_VmcBurst)->UseRealTime()->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK(BM_LiveLinkBurst)->UseRealTime()->Unit(benchmark::kMillisecond)->Iterations(5);

void BM_ArkitSolve(benchmark::State& state) {
  ArkitInput arkit;
  std::string error;
  if (!arkit.load(&error)) return state.SkipWithError(error.c_str());
  std::vector<double> w(arkit.targetCount(), 0.0);
  for (const char* n : {"mouthSmileLeft", "mouthSmileRight", "cheekSquintLeft", "cheekSquintRight", "jawOpen", "browInnerUp"})
    w[*arkit.target(n)] = 0.5;
  std::vector<double> out;
  for (auto _ : state) {
    arkit.retarget().solve(w, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ArkitSolve)->Unit(benchmark::kMicrosecond);

// Output rate: datagrams and bytes per second a receiver gets while the face moves.
void output(benchmark::State& state, std::unique_ptr<Plugin> plugin, const char* option) {
  UdpServer receiver;
  std::string error;
  receiver.open({"127.0.0.1", 0}, &error);
  StreamRig s(std::move(plugin), {option, "127.0.0.1:" + std::to_string(receiver.port())});
  std::uint64_t datagrams = 0, bytes = 0;
  for (auto _ : state) {
    // Half a second with the smile moving (every tick changes something).
    s.rig->post([](AuController& c) {
      static double v = 0;
      v = 5 - v;
      c.apply(TargetRequest{{{*channelByName("AU12L"), v}}, 0.02, true, kApiSource, std::nullopt});
    });
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(500);
    while (std::chrono::steady_clock::now() < end) {
      receiver.wait(20);
      receiver.poll([&](std::string_view d) -> std::optional<std::string> {
        ++datagrams;
        bytes += d.size();
        return std::nullopt;
      });
    }
  }
  const double seconds = 0.5 * double(state.iterations());
  state.counters["datagrams/s"] = double(datagrams) / seconds;
  state.counters["bytes/datagram"] = datagrams ? double(bytes) / double(datagrams) : 0;
}
void BM_VmcOut(benchmark::State& s) { output(s, makeVmcPlugin(), "--vmc-out"); }
void BM_OscOut(benchmark::State& s) { output(s, makeOscPlugin(), "--osc-out"); }
void BM_LiveLinkOut(benchmark::State& s) { output(s, makeLiveLinkPlugin(), "--livelink-out"); }
BENCHMARK(BM_VmcOut)->UseRealTime()->Unit(benchmark::kMillisecond)->Iterations(4);
BENCHMARK(BM_OscOut)->UseRealTime()->Unit(benchmark::kMillisecond)->Iterations(4);
BENCHMARK(BM_LiveLinkOut)->UseRealTime()->Unit(benchmark::kMillisecond)->Iterations(4);

}  // namespace
}  // namespace facsrig

BENCHMARK_MAIN();
