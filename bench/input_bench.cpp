// The input path's speed: device event -> AU target.
//  - BM_GamepadEventToTarget / BM_HidReportToTarget: CPU cost of one event
//    through the hub and mapping engine into the controller (one tick each).
//  - BM_*Rate: events per second the input path sustains, many per tick.
//  - BM_RigLatency: wall-clock time from an event arriving at a source to
//    its AU target being set on the running rig's simulation thread
//    (includes waiting for the next tick: at most 1/tick-rate).
//  - BM_DeviceReadout: the control panel's snapshot of every attached
//    device's controls, taken on the simulation thread every 4th tick.
#include <benchmark/benchmark.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

#include "input/device_hub.hpp"
#include "plugins/devices/device_readout.hpp"
#include "devices/hid_source.hpp"
#include "core/log.hpp"
#include "input/mapping.hpp"
#include "devices/testing/mock_device_source.hpp"
#include "devices/testing/mock_hid_backend.hpp"
#include "runtime/rig_runtime.hpp"

using namespace facsrig;
using namespace facsrig::input;
using namespace facsrig::plugins::devices;
using namespace facsrig::devices;
using namespace facsrig::core;
using namespace facsrig::runtime;

namespace {

Mapping shipped(const char* name) {
  auto m = loadMapping(std::string(FACSRIG_MAPPINGS_DIR) + "/" + name);
  if (auto* e = std::get_if<std::string>(&m)) throw std::runtime_error(*e);
  return std::get<Mapping>(m);
}

DeviceEvent added(const char* key, DeviceKind kind, std::uint16_t vid, std::uint16_t pid) {
  DeviceEvent e;
  e.type = DeviceEvent::Type::Added;
  e.device = key;
  e.info.key = key;
  e.info.kind = kind;
  e.info.vendorId = vid;
  e.info.productId = pid;
  return e;
}

DeviceEvent control(const char* name, double v) {
  DeviceEvent e;
  e.device = "pad";
  e.control = name;
  e.value = v;
  return e;
}

void BM_GamepadEventToTarget(benchmark::State& st) {
  DeviceHub hub({shipped("alfred-gamepad.json")}, 60);
  AuController c;
  hub.handle(added("pad", DeviceKind::Gamepad, 0x045e, 0x028e), c);
  const ChannelId au1 = *channelByName("AU1L");
  int i = 0;
  for (auto _ : st) {
    const double v = -0.2 - 0.7 * ((i++ & 63) / 63.0);
    hub.handle(control("lefty", v), c);
    hub.tick(c);  // no sources: just the engines
    benchmark::DoNotOptimize(c.target(au1));
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_GamepadEventToTarget);

void BM_DeviceReadout(benchmark::State& st) {
  DeviceHub hub({shipped("alfred-gamepad.json")}, 60);
  AuController c;
  for (int i = 0; i < st.range(0); ++i) {
    const std::string key = "pad" + std::to_string(i);
    hub.handle(added(key.c_str(), DeviceKind::Gamepad, 0x045e, 0x028e), c);
  }
  std::size_t rows = 0;
  for (auto _ : st) {
    const DeviceReadings r = readDevices(hub, c.tickCount());
    rows = 0;
    for (const auto& d : r.devices) rows += d.controls.size();
    benchmark::DoNotOptimize(rows);
  }
  st.counters["rows"] = double(rows);
}
BENCHMARK(BM_DeviceReadout)->Arg(1)->Arg(4);

void BM_HidReportToTarget(benchmark::State& st) {
  DeviceHub hub({shipped("fader-box-8.json")}, 60);
  AuController c;
  hub.handle(added("box", DeviceKind::Hid, 0x16c0, 0x27dd), c);
  DeviceEvent r;
  r.type = DeviceEvent::Type::Report;
  r.device = "box";
  r.report = {1, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  std::uint8_t v = 0;
  for (auto _ : st) {
    for (std::size_t b = 1; b <= 8; ++b) r.report[b] = std::uint8_t(v + b * 16);
    ++v;
    hub.handle(r, c);
    hub.tick(c);
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_HidReportToTarget);

// Many events per tick, as a fast device or a replay produces them.
void BM_GamepadEventRate(benchmark::State& st) {
  auto queue = std::make_shared<std::vector<DeviceEvent>>();
  DeviceHub hub({shipped("alfred-gamepad.json")}, 60);
  hub.addSource(std::make_unique<MockDeviceSource>(queue));
  AuController c;
  hub.handle(added("pad", DeviceKind::Gamepad, 0x045e, 0x028e), c);
  const char* axes[] = {"leftx", "lefty", "rightx", "righty", "lefttrigger", "righttrigger"};
  const std::size_t perTick = std::size_t(st.range(0));
  std::vector<DeviceEvent> batch;
  for (std::size_t i = 0; i < perTick; ++i) batch.push_back(control(axes[i % 6], ((i * 37) % 200) / 100.0 - 1.0));
  for (auto _ : st) {
    *queue = batch;
    hub.tick(c);
    c.tick();
  }
  st.SetItemsProcessed(st.iterations() * std::int64_t(perTick));
}
BENCHMARK(BM_GamepadEventRate)->Arg(1)->Arg(100)->Arg(1000);

// HID reports through the whole HID path: mock backend -> HidSource -> hub -> engine.
void BM_HidReportRate(benchmark::State& st) {
  auto backend = std::make_shared<MockHidBackend>();
  DeviceInfo d;
  d.vendorId = 0x16c0;
  d.productId = 0x27dd;
  d.path = "/mock/hidraw0";
  backend->plug(d);
  DeviceHub hub({shipped("fader-box-8.json")}, 60);
  const auto* ms = &hub.mappings();
  hub.addSource(std::make_unique<HidSource>(backend, nullptr, [ms](const DeviceInfo& x) { return findMapping(*ms, x) != nullptr; }, 1e9));
  AuController c;
  const int perTick = int(st.range(0));
  std::uint8_t v = 0;
  for (auto _ : st) {
    st.PauseTiming();
    for (int i = 0; i < perTick; ++i, ++v) backend->push(d.path, {1, v, std::uint8_t(v * 3), 0, 0, 0, 0, 0, 0, 0});
    st.ResumeTiming();
    hub.tick(c);
    c.tick();
  }
  st.SetItemsProcessed(st.iterations() * perTick);
}
BENCHMARK(BM_HidReportRate)->Arg(1)->Arg(256);

// A source another thread pushes into, for the live-rig latency.
class LockedSource : public DeviceSource {
 public:
  std::string_view name() const override { return "bench"; }
  void push(DeviceEvent e) {
    std::lock_guard l(m_);
    q_.push_back(std::move(e));
  }
  void poll(double, std::vector<DeviceEvent>& out) override {
    std::lock_guard l(m_);
    out.insert(out.end(), q_.begin(), q_.end());
    q_.clear();
  }

 private:
  std::mutex m_;
  std::vector<DeviceEvent> q_;
};

void BM_RigLatency(benchmark::State& st) {
  RuntimeOptions o;
  o.udp = false;
  o.idle = false;
  o.controller.tickHz = int(st.range(0));
  RigRuntime rig(o, RigProfile::permissive());
  auto hub = std::make_shared<DeviceHub>(std::vector<Mapping>{shipped("alfred-gamepad.json")}, o.controller.tickHz);
  auto src = std::make_unique<LockedSource>();
  LockedSource* source = src.get();
  hub->addSource(std::move(src));
  const ChannelId au1 = *channelByName("AU1L");
  std::atomic<std::int64_t> seenAt{0};
  rig.controllerForSetup().addObserver([&](const TargetChange& ch) {
    if (ch.channel == au1 && ch.source != kApiSource)
      seenAt = std::chrono::steady_clock::now().time_since_epoch().count();
  });
  rig.addTickHook([hub](AuController& c) { hub->tick(c); });
  rig.start();
  source->push(added("pad", DeviceKind::Gamepad, 0x045e, 0x028e));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  double total = 0, worst = 0;
  int i = 0;
  std::uint32_t lcg = 12345;
  for (auto _ : st) {
    // Events arrive at any phase of the tick: wait a pseudo-random part of a period first.
    lcg = lcg * 1664525u + 1013904223u;
    std::this_thread::sleep_for(std::chrono::microseconds((lcg >> 8) % std::uint32_t(1e6 / o.controller.tickHz)));
    seenAt = 0;
    const auto t0 = std::chrono::steady_clock::now();
    source->push(control("lefty", (i++ & 1) ? -1.0 : -0.5));
    while (seenAt == 0) std::this_thread::yield();
    const double us = double(seenAt.load() - t0.time_since_epoch().count()) / 1000.0;
    total += us;
    worst = std::max(worst, us);
    st.SetIterationTime(us / 1e6);
  }
  rig.stop();
  st.counters["mean_us"] = total / double(st.iterations());
  st.counters["worst_us"] = worst;
}
BENCHMARK(BM_RigLatency)->Arg(60)->Arg(240)->UseManualTime()->Iterations(120)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  setLogLevel(LogLevel::Warn);  // plug-in messages would drown the table
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
}
