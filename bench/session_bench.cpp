// Scripted sessions: how fast timelines step, OpenFace files parse, maps
// correlate and recordings are written (figures in the report / README).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "session/activation_map.hpp"
#include "session/frame_stepper.hpp"
#include "session/openface.hpp"
#include "session/recorder.hpp"

using namespace facsrig;
using namespace facsrig::core;
using namespace facsrig::session;

namespace {

// A 60 s OpenFace-like performance at 30 fps: 1800 rows, 17 AU intensities.
std::string openFaceText() {
  std::string s = "frame, face_id, timestamp, confidence, success";
  const int aus[] = {1, 2, 4, 5, 6, 7, 9, 10, 12, 14, 15, 17, 20, 23, 25, 26, 45};
  for (int a : aus) s += ", AU" + std::string(a < 10 ? "0" : "") + std::to_string(a) + "_r";
  s += ", AU28_c\n";
  char buf[64];
  for (int f = 0; f < 1800; ++f) {
    std::snprintf(buf, sizeof buf, "%d, 0, %.3f, 0.98, 1", f + 1, f / 30.0);
    s += buf;
    for (int i = 0; i < 17; ++i) {
      std::snprintf(buf, sizeof buf, ", %.2f", 2.5 + 2.5 * ((f * (i + 3)) % 97) / 97.0 - 1.0);
      s += buf;
    }
    s += f % 40 < 5 ? ", 1\n" : ", 0\n";
  }
  return s;
}

Timeline performance() {
  return std::get<Timeline>(parseOpenFace(openFaceText(), "bench.csv", OpenFaceOptions{}, nullptr, nullptr));
}

}  // namespace

static void BM_OpenFaceParse(benchmark::State& state) {
  const std::string text = openFaceText();
  for (auto _ : state) {
    auto r = parseOpenFace(text, "bench.csv", OpenFaceOptions{}, nullptr, nullptr);
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(state.iterations() * 1800);  // rows
  state.SetBytesProcessed(state.iterations() * std::int64_t(text.size()));
}
BENCHMARK(BM_OpenFaceParse)->Unit(benchmark::kMillisecond);

// Offline frame stepping without rendering: the per-frame cost the renderer adds to.
static void BM_FrameStepping30fps(benchmark::State& state) {
  const Timeline t = performance();
  for (auto _ : state) {
    AuController face(ControllerConfig{60, 1, 0.1});
    TimelinePlayer player(t, 60);
    FrameStepper frames(face, player, 30.0);
    FaceState s;
    while (frames.next(s)) benchmark::DoNotOptimize(s.current.data());
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(frameCount(t.duration(), 30.0)));  // frames
}
BENCHMARK(BM_FrameStepping30fps)->Unit(benchmark::kMillisecond);

static void BM_ActivationMapAndCorrelation(benchmark::State& state) {
  const Timeline t = performance();
  const auto aus = defaultMapAus({&t});
  for (auto _ : state) {
    const ActivationMap a = buildActivationMap(t, ControllerConfig{60, 1, 0.1}, 30.0, aus);
    benchmark::DoNotOptimize(correlation2d(a, a));
  }
}
BENCHMARK(BM_ActivationMapAndCorrelation)->Unit(benchmark::kMillisecond);

// One recorded row per tick (a busy live session), flushed every tick.
static void BM_RecorderRowPerTick(benchmark::State& state) {
  const std::string path = "/tmp/facsrig_bench_recording_" + std::to_string(::getpid()) + ".csv";
  std::filesystem::remove(path);
  std::string error;
  auto r = Recorder::create(path, 60, 0, &error);
  const ChannelId au12 = *channelByName("AU12L");
  std::uint64_t tick = 0;
  for (auto _ : state) {
    r->observe(TargetChange{tick, au12, double(tick % 50) / 10.0, 0.1, 0});
    r->flush(tick);
    ++tick;
  }
  r->close(tick);
  state.SetItemsProcessed(state.iterations());
  std::filesystem::remove(path);
}
BENCHMARK(BM_RecorderRowPerTick);

BENCHMARK_MAIN();
