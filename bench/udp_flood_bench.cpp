// The UDP service under load (issue 15): for each load, the tick rate the
// engine keeps and the latency of a `get` sent by a well-behaved client.
// A small executable rather than Google Benchmark: each case is a few seconds
// of wall time with a flood running in another thread.
//
//   udp_flood_bench [seconds per case, default 3]
#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "net/udp_client.hpp"
#include "runtime/rig_runtime.hpp"

using namespace facsrig;
using namespace facsrig::core;
using namespace facsrig::net;
using namespace facsrig::runtime;
using Clock = std::chrono::steady_clock;

namespace {

struct Load {
  const char* name;
  std::string datagram;  // empty: no load
  double perSecond;      // 0: as fast as one thread can send
};

std::string nestedPreset() {
  std::string d = R"({"cmd":"preset","name":"openfacs-surprise","intensity":)";
  const std::size_t depth = (65400 - d.size() - 1) / 2;  // 64 KB: the largest UDP payload is 65,507 bytes
  return d + std::string(depth, '[') + std::string(depth, ']') + "}";
}

// 64 KB that nest only two levels: passes the depth scan, costs a full parse.
std::string wideSet() {
  std::string d = R"({"cmd":"set","aus":{)";
  for (int i = 0; d.size() < 65400 - 40; ++i) d += "\"AU12_" + std::to_string(i) + "\":1,";
  d.back() = '}';
  return d + "}";
}

double cpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + double(u.ru_utime.tv_usec + u.ru_stime.tv_usec) / 1e6;
}

void runCase(const Load& load, double seconds, int tickHz) {
  RuntimeOptions o;
  o.controller.tickHz = tickHz;
  o.listen = Endpoint{"127.0.0.1", 0};
  o.idle = false;
  RigRuntime rig(o, RigProfile::permissive());
  std::string error;
  if (!rig.open(&error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return;
  }
  rig.start();
  std::atomic<bool> running{true};
  std::atomic<std::uint64_t> sent{0};
  std::thread flooder([&] {
    if (load.datagram.empty()) return;
    test::UdpClient f(rig.port());
    const auto start = Clock::now();
    while (running) {
      if (load.perSecond > 0) {
        const auto due = start + std::chrono::duration_cast<Clock::duration>(
                                     std::chrono::duration<double>(double(sent) / load.perSecond));
        std::this_thread::sleep_until(due);
      }
      f.send(load.datagram);
      ++sent;
    }
  });
  test::UdpClient client(rig.port());
  std::vector<double> latency;
  const double cpu0 = cpuSeconds();
  const std::uint64_t tick0 = rig.latest().tick;
  const auto t0 = Clock::now();
  for (long id = 1; Clock::now() - t0 < std::chrono::duration<double>(seconds); ++id) {
    const auto s = Clock::now();
    if (client.requestWithId(R"({"cmd":"get"})", id, 1000))
      latency.push_back(std::chrono::duration<double, std::milli>(Clock::now() - s).count());
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  const double ticks = double(rig.latest().tick - tick0) / wall;
  const double cpu = (cpuSeconds() - cpu0) / wall * 100.0;
  running = false;
  flooder.join();
  rig.stop();
  std::sort(latency.begin(), latency.end());
  auto pct = [&](double p) { return latency.empty() ? -1.0 : latency[std::size_t(p * double(latency.size() - 1))]; };
  std::printf("%-44s %5d Hz  ticks/s %7.1f  get ms median %6.2f p99 %6.2f max %6.2f  (%zu gets)  sent/s %8.0f  cpu %5.1f%%\n",
              load.name, tickHz, ticks, pct(0.5), pct(0.99), latency.empty() ? -1.0 : latency.back(), latency.size(),
              double(sent) / wall, cpu);
}

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 3.0;
  setLogSink([](LogLevel, std::string_view) {});
  const std::vector<Load> loads{
      {"idle", "", 0},
      {"150/s nested 64 KB presets (issue 15)", nestedPreset(), 150},
      {"unlimited nested 64 KB presets", nestedPreset(), 0},
      {"150/s wide 64 KB sets (full parse)", wideSet(), 150},
      {"unlimited wide 64 KB sets (full parse)", wideSet(), 0},
      {"unlimited valid sets", R"({"cmd":"set","aus":{"AU12":3},"speed":0.5})", 0},
      {"1/s nested 64 KB presets (slow rate)", nestedPreset(), 1},
  };
  for (const Load& l : loads) runCase(l, seconds, 60);
  runCase(loads[0], seconds, 1000);  // idle CPU at 1000 Hz: sleeps to the deadline, no spinning
  runCase(loads[1], seconds, 1000);
  return 0;
}
