// `facsrig bench`: headless frame rate of a model, so facsrig can be compared
// with other renderers on the same file. Every frame reads the pixels back.
// Three kinds of frames: "static" keeps every morph target's weight at 0,
// "morph" changes every weight every frame, and "held" keeps them at one
// frame of the morph curve - the same kind of face as "morph" (wrinkles in,
// mouth open), blended once - so morph against held is what animating costs
// and held against static what the expression's own look costs. They run
// in turn, in short blocks, so a drift in the machine's speed falls on all
// three alike. As in a sequence rendered offline, each frame is told the
// next one's pose, so its blending runs ahead on the helper thread
// (--no-blend-ahead: each frame blends its own, as the live window does).
// One line per configuration; with --stages, a second, profiled pass per
// configuration prints where a frame's time goes.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <memory>

#include "core/au_list.hpp"
#include "app/commands.hpp"
#include "render/offscreen_renderer.hpp"
#include "render/rasteriser_threads.hpp"
#include "image/png_encoder.hpp"
#include "app/render_setup.hpp"
#include "runtime/run_options.hpp"

namespace facsrig::app {
namespace {

struct BenchSettings {
  std::string model;
  std::string profile;
  std::vector<std::string> sizes;
  std::vector<std::string> aa;
  int frames = 300;
  std::string camera = "front";
  bool stages = false;
  bool noBlendAhead = false;
  bool noCpuCull = false;
  bool noSkinFlush = false;
  bool msaaWholeFrame = false;
};

struct Result {
  double fps = 0, blendMs = 0, uploadMs = 0, cpuMs = 0, cullMs = 0, culled = 0, uploaded = 0;
};

// Process CPU time (all threads, llvmpipe's included): on a shared machine
// it shows what a frame costs when wall-clock fps is diluted by other load.
double cpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + double(ts.tv_nsec) * 1e-9;
}

enum class Weights { Rest, Held, Animated };
constexpr int kKinds = 3;
// Frames a block measures; each block starts with one frame more, not
// measured, whose blending and culling could not run ahead (the frame
// before was of another kind).
constexpr int kBlock = 10;

// Every weight of `p` at frame `f` of the morph curve.
void morphCurve(render::ModelPose& p, int f) {
  for (std::size_t m = 0; m < p.weights.size(); ++m)
    for (std::size_t t = 0; t < p.weights[m].size(); ++t)
      p.weights[m][t] = 0.5f + 0.45f * float(std::sin(0.07 * f + 0.9 * double(t)));
}

// One kind of frame across its blocks: its poses and what it measured.
struct Series {
  Weights weights = Weights::Rest;
  render::ModelPose pose, next;
  int clock = 0;  // the morph curve's frame
  int measured = 0;
  double seconds = 0, cpu = 0, blend = 0, upload = 0, cull = 0, culled = 0, uploaded = 0;
  render::StageTimer* timer = nullptr;

  Result result() const {
    const double n = std::max(measured, 1);
    return {measured / std::max(seconds, 1e-9), blend / n, upload / n, cpu * 1000.0 / n, cull / n, culled / n, uploaded / n};
  }
};

void renderFrame(render::OffscreenRenderer& r, Series& s, bool ahead, image::Image& image) {
  if (s.weights == Weights::Animated) {
    morphCurve(s.pose, s.clock);
    morphCurve(s.next, s.clock + 1);
    ++s.clock;
  }
  r.renderPose(s.pose, image, nullptr, ahead ? &s.next : nullptr);
}

// The lead-in frame, then up to kBlock measured ones. With a stage timer,
// each measured frame is PNG-encoded too, as `render --frames` does.
void runBlock(render::OffscreenRenderer& r, Series& s, bool ahead, int frames, image::Image& image,
              std::vector<std::uint8_t>& png) {
  renderFrame(r, s, ahead, image);
  r.renderer().setStageTimer(s.timer);
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = cpuSeconds();
  for (int f = 0; f < frames; ++f) {
    renderFrame(r, s, ahead, image);
    const render::FrameStats& st = r.renderer().stats();
    s.blend += st.blendMs + st.aheadMs;
    s.upload += st.uploadMs;
    s.cull += st.cullMs;
    s.culled += st.culledTriangles;
    s.uploaded += st.uploadedVertices;
    if (s.timer) {
      const auto e0 = std::chrono::steady_clock::now();
      encodePng(image, png, nullptr);
      s.timer->add(render::Stage::Encode, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - e0).count());
      s.timer->endFrame();
    }
  }
  s.cpu += cpuSeconds() - c0;
  s.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  s.measured += frames;
  r.renderer().setStageTimer(nullptr);
}

// `frames` measured frames of each kind, in turn, block by block; with
// `timers` (one per kind), every stage is timed (glFinish between them).
std::array<Result, kKinds> run(render::OffscreenRenderer& r, bool ahead, int frames,
                               const std::array<render::StageTimer*, kKinds>& timers = {}) {
  std::array<Series, kKinds> series;
  image::Image image;
  std::vector<std::uint8_t> png;
  for (int k = 0; k < kKinds; ++k) {
    Series& s = series[std::size_t(k)];
    s.weights = Weights(k);
    s.pose = render::restPose(r.model());
    if (s.weights == Weights::Held) morphCurve(s.pose, 0);
    s.next = s.pose;
    s.timer = timers[std::size_t(k)];
    // Warm-up frames: shader variants, framebuffer creation, caches.
    for (int f = 0; f < 5; ++f) renderFrame(r, s, ahead, image);
  }
  for (int done = 0; done < frames; done += kBlock)
    for (Series& s : series) runBlock(r, s, ahead, std::min(kBlock, frames - done), image, png);
  return {series[0].result(), series[1].result(), series[2].result()};
}

// The per-stage table of one configuration, the three kinds side by side.
void printStages(render::OffscreenRenderer& r, bool ahead, int frames) {
  const render::GlApi& gl = r.glApi();
  render::StageTimer st(&gl), he(&gl), mo(&gl);
  const std::array<Result, kKinds> res = run(r, ahead, frames, {&st, &he, &mo});
  std::printf("    %-16s %9s %9s %9s\n", "stage (ms)", "static", "held", "morph");
  double ts = 0, th = 0, tm = 0;
  for (int i = 0; i < int(render::Stage::Count); ++i) {
    const auto stage = render::Stage(i);
    ts += st.meanMs(stage);
    th += he.meanMs(stage);
    tm += mo.meanMs(stage);
    std::printf("    %-16s %9.2f %9.2f %9.2f\n", std::string(render::stageName(stage)).c_str(), st.meanMs(stage),
                he.meanMs(stage), mo.meanMs(stage));
  }
  std::printf("    %-16s %9.2f %9.2f %9.2f   (profiled: %.1f / %.1f / %.1f fps with glFinish per stage and PNG encoding)\n",
              "sum", ts, th, tm, res[0].fps, res[1].fps, res[2].fps);
  std::printf("    vertices uploaded a frame: static %.0f, held %.0f, morph %.0f\n", res[0].uploaded, res[1].uploaded,
              res[2].uploaded);
  std::fflush(stdout);
}

int runBench(BenchSettings& s) {
  if (s.sizes.empty()) s.sizes = {"1280x720", "512x512"};
  if (s.aa.empty()) s.aa = {"none", "fxaa"};
  auto view = render::cameraViewByName(s.camera);
  if (!view) {
    std::cerr << "facsrig bench: --camera '" << s.camera << "': expected front, three-quarter or profile\n";
    return 2;
  }
  std::vector<render::Antialiasing> modes;
  for (const auto& a : s.aa) {
    auto m = render::antialiasingByName(a);
    if (!m) {
      std::cerr << "facsrig bench: --aa '" << a << "': expected none, fxaa or msaa\n";
      return 2;
    }
    modes.push_back(*m);
  }
  std::vector<std::pair<int, int>> sizes;
  for (const auto& sz : s.sizes) {
    int w = 0, h = 0;
    std::string error;
    if (!core::parseSize(sz, w, h, &error)) {
      std::cerr << "facsrig bench: --size " << error << "\n";
      return 2;
    }
    sizes.emplace_back(w, h);
  }
  auto loaded = loadCharacter(s.model, s.profile);
  if (auto* e = std::get_if<std::string>(&loaded)) {
    std::cerr << "facsrig bench: " << *e << "\n";
    return 1;
  }
  auto& ch = std::get<LoadedCharacter>(loaded);
  const std::string name = s.model.empty() ? defaultModelPath() : s.model;
  std::size_t targets = 0;
  for (const auto& m : ch.model.meshes) targets += m.targetNames.size();
  const std::size_t verts = ch.model.vertexCount(), tris = ch.model.triangleCount();
  render::OffscreenOptions o;
  o.width = sizes[0].first;
  o.height = sizes[0].second;
  o.camera = *view;
  o.allowMissing = true;  // the benchmark drives the model's own targets
  auto created = render::OffscreenRenderer::create(std::move(ch.model), std::move(ch.profile), o);
  if (auto* e = std::get_if<std::string>(&created)) {
    std::cerr << "facsrig bench: " << *e << "\n";
    return 1;
  }
  auto& r = *std::get<std::unique_ptr<render::OffscreenRenderer>>(created);
  std::cout << "facsrig bench: " << name << ": " << verts << " vertices, " << tris << " triangles, " << targets
            << " morph targets; " << r.glVersion() << "; " << s.frames << " frames each, glReadPixels every frame; LP_NUM_THREADS "
            << render::rasteriserThreadsSetting() << "\n";
  for (const auto& [w, h] : sizes) {
    std::string error;
    if (!r.resize(w, h, &error)) {
      std::cerr << "facsrig bench: " << error << "\n";
      return 1;
    }
    for (render::Antialiasing aa : modes) {
      r.setAntialiasing(aa);
      const bool ahead = !s.noBlendAhead;
      r.renderer().setCpuCulling(!s.noCpuCull);
      r.renderer().setSkinFlush(!s.noSkinFlush);
      r.renderer().setMsaaCharacterRect(!s.msaaWholeFrame);
      const auto [st, he, mo] = run(r, ahead, s.frames);
      char line[400];
      std::snprintf(line, sizeof line,
                    "%5dx%-5d aa %-5s static %6.1f fps (cpu %5.1f ms)   held %6.1f fps (cpu %5.1f ms)   morph %6.1f fps (cpu "
                    "%5.1f ms; blend %.2f ms%s, upload %.2f ms of %.0f vertices, cull %.2f ms for %.0f triangles; frame "
                    "time %+.1f %% over static, %+.1f %% over held)\n",
                    w, h, std::string(render::antialiasingName(aa)).c_str(), st.fps, st.cpuMs, he.fps, he.cpuMs, mo.fps,
                    mo.cpuMs, mo.blendMs, ahead ? " ahead" : "", mo.uploadMs, mo.uploaded, mo.cullMs, mo.culled,
                    (st.fps / mo.fps - 1.0) * 100.0, (he.fps / mo.fps - 1.0) * 100.0);
      std::cout << line << std::flush;
      if (s.stages) printStages(r, ahead, s.frames);
    }
  }
  return 0;
}

}  // namespace

CommandEntry addBenchCommand(CLI::App& app) {
  auto s = std::make_shared<BenchSettings>();
  CLI::App* sub = app.add_subcommand("bench", "Measure headless rendering speed (with and without morphing and antialiasing)");
  sub->add_option("--model", s->model, "glTF 2.0 model (default: the bundled head)");
  sub->add_option("--profile", s->profile, "Rig profile (only loaded and checked; the bench drives every morph target)");
  sub->add_option("--size", s->sizes, "Frame size(s) WIDTHxHEIGHT (default: 1280x720 and 512x512)");
  sub->add_option("--aa", s->aa, "Antialiasing mode(s): none, fxaa, msaa (default: none and fxaa)");
  sub->add_flag("--no-blend-ahead", s->noBlendAhead,
                "Blend each frame's morph targets in its own frame (as the live window does) instead of while the one before is drawn");
  sub->add_flag("--no-cpu-cull", s->noCpuCull,
                "Leave every triangle to llvmpipe instead of dropping the large parts' back faces (and, single-sampled, what falls between the pixel centres) on the CPU first");
  sub->add_flag("--no-skin-flush", s->noSkinFlush,
                "Keep each frame one llvmpipe scene instead of handing the skin to the rasterisers before the rest is drawn");
  sub->add_flag("--msaa-whole-frame", s->msaaWholeFrame,
                "With msaa, copy the backdrop into and resolve the whole multisampled frame instead of only the rectangle that holds the character");
  sub->add_option("--frames", s->frames, "Frames per configuration")->check(CLI::Range(1, 1000000))->capture_default_str();
  sub->add_option("--camera", s->camera, "front, three-quarter or profile")->capture_default_str();
  sub->add_flag("--stages", s->stages, "Also time each stage (blend, upload, draw groups, AA, readback, PNG encode)");
  return {sub, [s] { return runBench(*s); }};
}

}  // namespace facsrig::app
