// Offline rendering throughput of a timeline (`facsrig render --timeline`):
// the bundled head on OSMesa, frames per second at 512x512 and 1024x1024,
// render + pixel readback ("render") and with PNG encoding too ("png").
#include <benchmark/benchmark.h>
#include <malloc.h>
#include <unistd.h>

#include <filesystem>
#include <memory>

#include "session/frame_stepper.hpp"
#include "render/offscreen_renderer.hpp"
#include "app/render_setup.hpp"
#include "session/timeline_render.hpp"

using namespace facsrig;
using namespace facsrig::core;
using namespace facsrig::session;
using namespace facsrig::render;
using namespace facsrig::app;
using namespace facsrig::image;

namespace {

// 4 s of expression changes, envelopes and speeds (the kind of stimulus researchers render).
Timeline stimulus() {
  auto r = parseTimelineCsv(
      "time,AU1,AU2,AU4,AU5,AU6,AU12,AU15,AU26,speed,onset,apex,offset\n"
      "0,3,3,,3,,,,3,0.1,,,\n"
      "1,0,0,,0,4,4,,0,0.2,,,\n"
      "2,,,4,,,,4,,,0.3,0.5,0.4\n"
      "4,,,,,,,,,,,,\n",
      "bench.csv", nullptr);
  return std::get<Timeline>(r);
}

class NullSink : public FrameSink {
 public:
  bool write(const Image& f, std::string*) override {
    benchmark::DoNotOptimize(f.rgba.data());
    return true;
  }
  bool finish(std::string*) override { return true; }
  std::string describe() const override { return "null"; }
};

void renderBench(benchmark::State& state, bool png) {
  mallopt(M_TRIM_THRESHOLD, 512 << 20);  // as main() does: heap trimming halves llvmpipe throughput
  mallopt(M_TOP_PAD, 64 << 20);
  auto loaded = loadCharacter("", "");
  if (auto* e = std::get_if<std::string>(&loaded)) {
    state.SkipWithError(e->c_str());
    return;
  }
  auto& ch = std::get<LoadedCharacter>(loaded);
  render::OffscreenOptions o;
  o.width = o.height = int(state.range(0));
  auto created = render::OffscreenRenderer::create(std::move(ch.model), std::move(ch.profile), o);
  if (auto* e = std::get_if<std::string>(&created)) {
    state.SkipWithError(e->c_str());
    return;
  }
  auto& renderer = *std::get<std::unique_ptr<render::OffscreenRenderer>>(created);
  const FrameRenderer draw = [&](const FaceState& s, const FaceState* next, Image& img, std::string* e) {
    return renderer.render(s, img, e, next);
  };
  const Timeline t = stimulus();
  std::uint64_t frames = 0;
  int run = 0;
  for (auto _ : state) {
    AuController face(ControllerConfig{60, 1, 0.1});
    face.setSupported(renderer.profile().supportedChannels());
    TimelinePlayer player(t, 60);
    FrameStepper stepper(face, player, 30.0);
    std::string error;
    std::unique_ptr<FrameSink> sink;
    const std::string dir = "/tmp/facsrig_bench_frames_" + std::to_string(::getpid()) + "_" + std::to_string(run++);
    if (png) sink = makePngDirectorySink(dir, stepper.frames(), &error);
    else sink = std::make_unique<NullSink>();
    TimelineRenderStats stats;
    if (!sink || !renderTimeline(stepper, draw, *sink, nullptr, &stats, &error)) {
      state.SkipWithError(error.c_str());
      break;
    }
    frames += stats.frames;
    std::filesystem::remove_all(dir);
  }
  state.counters["fps"] = benchmark::Counter(double(frames), benchmark::Counter::kIsRate);
}

}  // namespace

static void BM_TimelineRender(benchmark::State& state) { renderBench(state, false); }
static void BM_TimelineRenderPng(benchmark::State& state) { renderBench(state, true); }
BENCHMARK(BM_TimelineRender)->Arg(512)->Arg(1024)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);
BENCHMARK(BM_TimelineRenderPng)->Arg(512)->Arg(1024)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

BENCHMARK_MAIN();
