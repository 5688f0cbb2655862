// Core throughput: datagrams parsed and applied per second, engine ticks per
// second with idle motion on. Run: build/bench/core_bench
#include <benchmark/benchmark.h>

#include <cstring>

#include "core/api.hpp"
#include "support/openfacs_messages.hpp"
#include "core/rig_profile.hpp"
#include "runtime/rig_runtime.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <thread>

using namespace facsrig;
using namespace facsrig::core;
using namespace facsrig::runtime;
using namespace facsrig::net;

static void BM_ApiOpenFacsDatagram(benchmark::State& state) {
  AuController c;
  Api api(c);
  for (auto _ : state) benchmark::DoNotOptimize(api.handle(test::kOpenFacsSurprise));
  state.SetItemsProcessed(state.iterations());
  state.SetLabel("datagrams parsed+applied");
}
BENCHMARK(BM_ApiOpenFacsDatagram);

static void BM_ApiSetCommandWithReply(benchmark::State& state) {
  AuController c;
  Api api(c);
  const std::string d = R"({"cmd":"set","aus":{"AU12":3,"AU6L":"B"},"speed":0.2,"merge":true,"id":17})";
  for (auto _ : state) benchmark::DoNotOptimize(api.handle(d));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ApiSetCommandWithReply);

static void BM_ApiRejectGarbage(benchmark::State& state) {
  setLogSink([](LogLevel, std::string_view) {});
  AuController c;
  Api api(c);
  for (auto _ : state) benchmark::DoNotOptimize(api.handle("{\"AU1\": 3, \"AU99\": 1}"));
  state.SetItemsProcessed(state.iterations());
  setLogSink(nullptr);
}
BENCHMARK(BM_ApiRejectGarbage);

static void BM_EngineTickIdleOn(benchmark::State& state) {
  AuController c(ControllerConfig{60, 1, 0.1});
  Api api(c);
  api.handle(test::kOpenFacsSurprise);
  for (auto _ : state) c.tick();
  state.SetItemsProcessed(state.iterations());
  state.SetLabel("ticks (all channels, idle on)");
}
BENCHMARK(BM_EngineTickIdleOn);

static void BM_EngineTickSnapshotEvaluate(benchmark::State& state) {
  // A tick plus what the renderer does with it: snapshot and profile evaluation.
  std::string text = R"({"format":"facsrig-profile/1","channels":{)";
  bool first = true;
  for (const Channel& ch : channels()) {
    if (!first) text += ",";
    first = false;
    text += "\"" + ch.name + "\":{\"targets\":{\"" + ch.name + "_a\":1,\"" + ch.name + "_b\":0.3}}";
  }
  text += R"(},"idle":{"mouth_L":{"targets":{"m":1}},"neck_twist":{"rotate":[{"node":"head","axis":[0,1,0],"degrees":5}]}}})";
  auto parsed = RigProfile::parse(text, "bench");
  const RigProfile& p = std::get<RigProfile>(parsed);
  AuController c(ControllerConfig{60, 1, 0.1});
  Api api(c);
  api.handle(test::kOpenFacsSurprise);
  FaceState s;
  RigPose pose;
  for (auto _ : state) {
    c.tick();
    c.snapshot(s);
    p.evaluate(s, pose);
    benchmark::DoNotOptimize(pose.weights.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_EngineTickSnapshotEvaluate);

// End to end over a real loopback socket: datagrams received and applied per
// second by the running rig (the sender runs flat out; drops are reported).
static void BM_UdpLoopbackOpenFacs(benchmark::State& state) {
  setLogSink([](LogLevel, std::string_view) {});
  RuntimeOptions o;
  o.listen = Endpoint{"127.0.0.1", 0};
  RigRuntime rig(o, RigProfile::permissive());
  std::string error;
  if (!rig.open(&error)) {
    state.SkipWithError(error.c_str());
    return;
  }
  rig.start();
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(rig.port());
  to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const std::size_t len = std::strlen(test::kOpenFacsSurprise);
  std::uint64_t sent = 0;
  const auto start = std::chrono::steady_clock::now();
  for (auto _ : state) {
    ::sendto(fd, test::kOpenFacsSurprise, len, 0, reinterpret_cast<sockaddr*>(&to), sizeof to);
    ++sent;
  }
  // Let the rig drain what was queued.
  std::uint64_t seen = 0;
  for (int i = 0; i < 100; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const std::uint64_t now = rig.apiStats().datagrams;
    if (now == seen) break;
    seen = now;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  rig.stop();
  ::close(fd);
  const ApiStats s = rig.apiStats();
  state.counters["applied_per_s"] = double(s.legacyApplied) / seconds;
  state.counters["dropped_pct"] = 100.0 * double(sent - s.datagrams) / double(sent);
  setLogSink(nullptr);
}
BENCHMARK(BM_UdpLoopbackOpenFacs)->Iterations(200000)->UseRealTime();

BENCHMARK_MAIN();
