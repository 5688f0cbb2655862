// The default head's costs outside the frame loop: loading it, loading its
// identity modes, switching identity (the bake alone, and bake + re-upload +
// the next 1280x720 frame against a plain frame), blending every target and
// skinning. The blend's share of a frame is in `facsrig bench` (blend ms).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/render_setup.hpp"
#include "model/identity.hpp"
#include "render/appearance.hpp"
#include "render/camera.hpp"
#include "render/facing_cull.hpp"
#include "render/morph_blender.hpp"
#include "render/offscreen_renderer.hpp"
#include "render/skinner.hpp"

#include <glm/gtc/matrix_transform.hpp>

using namespace facsrig;
using namespace facsrig::core;
using namespace facsrig::app;
using namespace facsrig::model;
using namespace facsrig::render;
using namespace facsrig::image;

namespace {

std::string identityPath() {
  return (std::filesystem::path(defaultModelPath()).parent_path() / "identity.bin").string();
}

LoadedCharacter head() {
  auto c = loadCharacter("", "");
  if (auto* e = std::get_if<std::string>(&c)) {
    std::fprintf(stderr, "face_bench: %s\n", e->c_str());
    std::abort();
  }
  return std::move(std::get<LoadedCharacter>(c));
}

void BM_LoadHead(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(head());
}
BENCHMARK(BM_LoadHead)->Unit(benchmark::kMillisecond)->Iterations(5);

void BM_LoadIdentityModes(benchmark::State& state) {
  const LoadedCharacter c = head();
  for (auto _ : state) {
    render::AppearanceRuntime rt;
    if (auto e = rt.loadIdentities(c.model, identityPath())) state.SkipWithError(e->c_str());
    benchmark::DoNotOptimize(rt.modes());
  }
}
BENCHMARK(BM_LoadIdentityModes)->Unit(benchmark::kMillisecond)->Iterations(5);

void BM_IdentityBake(benchmark::State& state) {
  LoadedCharacter c = head();
  render::AppearanceRuntime rt;
  if (auto e = rt.loadIdentities(c.model, identityPath())) state.SkipWithError(e->c_str());
  std::uint64_t k = 1;
  for (auto _ : state) {
    render::AppearanceChange change;
    change.identity = model::drawIdentity(k++, rt.modes());
    rt.apply(c.model, change);
  }
}
BENCHMARK(BM_IdentityBake)->Unit(benchmark::kMillisecond)->Iterations(20);

// arg 0: a plain frame; arg 1: an identity switch, then the frame.
void BM_FrameAfterSwitch(benchmark::State& state) {
  LoadedCharacter c = head();
  render::AppearanceRuntime rt;
  if (auto e = rt.loadIdentities(c.model, identityPath())) state.SkipWithError(e->c_str());
  render::OffscreenOptions o;
  o.width = 1280;
  o.height = 720;
  auto created = render::OffscreenRenderer::create(std::move(c.model), std::move(c.profile), o);
  if (auto* e = std::get_if<std::string>(&created)) {
    state.SkipWithError(e->c_str());
    return;
  }
  auto& r = *std::get<std::unique_ptr<render::OffscreenRenderer>>(created);
  const render::ModelPose pose = render::restPose(r.model());
  Image image;
  for (int f = 0; f < 3; ++f) r.renderPose(pose, image);  // warm-up
  std::uint64_t k = 1;
  for (auto _ : state) {
    if (state.range(0)) {
      render::AppearanceChange change;
      change.identity = model::drawIdentity(k++, rt.modes());
      r.changeAppearance(rt, change);
    }
    r.renderPose(pose, image);
  }
}
BENCHMARK(BM_FrameAfterSwitch)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(20);

// Morph blending (render/morph_blender) of the head with every target active,
// each weight changing every frame, as `facsrig bench` drives it; arg 1:
// split between this thread and a helper, as the renderer does.
void BM_BlendEveryTarget(benchmark::State& state) {
  const LoadedCharacter c = head();
  const VertexStream& s = c.model.meshes[0].streams[0];
  render::MorphBlender blender(s);
  render::HelperThread helper;
  std::vector<float> weights(s.targets.size());
  std::size_t deltas = 0;
  for (const auto& t : s.targets) deltas += t.vertex.size();
  int frame = 0;
  for (auto _ : state) {
    ++frame;
    for (std::size_t t = 0; t < weights.size(); ++t) weights[t] = 0.3f + 0.2f * float((frame + int(t)) % 5) / 4.0f;
    blender.blend(weights, state.range(0) ? &helper : nullptr);
    benchmark::DoNotOptimize(blender.positions().data());
  }
  state.counters["deltas"] = double(deltas);
}
BENCHMARK(BM_BlendEveryTarget)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// CPU skinning (render/skinner) of the head's 28,911 vertices, as a
// third-party character with a neck would be: three joints, each vertex
// weighted by height between two of them, the top joint turning every frame;
// arg 1: split with a helper thread, as the renderer does.
void BM_SkinHead(benchmark::State& state) {
  LoadedCharacter c = head();
  VertexStream& s = c.model.meshes[0].streams[0];
  s.joints.assign(s.positions.size(), glm::u16vec4(0, 1, 2, 0));
  s.weights.resize(s.positions.size());
  for (std::size_t v = 0; v < s.positions.size(); ++v) {
    const float t = glm::clamp((s.positions[v].y + 0.05f) / 0.1f, 0.0f, 1.0f);  // metres about the neck pivot
    s.weights[v] = glm::vec4(1.0f - t, t * (1.0f - t) * 2.0f, t * t, 0.0f);
    s.weights[v] /= s.weights[v].x + s.weights[v].y + s.weights[v].z;
  }
  render::Skinner skinner(s);
  render::HelperThread helper;
  float angle = 0.0f;
  for (auto _ : state) {
    angle += 0.01f;
    // Three joints: the neck's two stay, the head turns (as the renderer would pass them).
    const glm::mat4 turn = glm::rotate(glm::mat4(1.0f), angle, glm::vec3(0, 1, 0));
    const std::vector<glm::mat4> joints{glm::mat4(1.0f), glm::mat4(1.0f), turn};
    const std::vector<glm::mat3> normals{glm::mat3(1.0f), glm::mat3(1.0f), glm::mat3(turn)};
    skinner.skin(s.positions, s.normals, joints, normals, state.range(0) ? &helper : nullptr);
    benchmark::DoNotOptimize(skinner.positions().data());
  }
  state.counters["vertices"] = double(s.positions.size());
}
BENCHMARK(BM_SkinHead)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// Dropping the back faces on the CPU (render/facing_cull), single-threaded:
// projecting the head's vertices, then keeping the triangles of its large
// one-sided parts that can face a front camera at 512x512 (arg 0: project,
// 1: keep, 2: both, 3: keep, also dropping what falls between the pixel
// centres).
void BM_CullBackFaces(benchmark::State& state) {
  const LoadedCharacter c = head();
  const VertexStream& s = c.model.meshes[0].streams[0];
  std::vector<std::uint32_t> indices;
  for (const Primitive& p : c.model.meshes[0].primitives)
    if (p.indices.size() >= 1024 * 3) indices.insert(indices.end(), p.indices.begin(), p.indices.end());
  const Camera cam = frameBounds(c.model.framingBounds(), CameraView::Front, 1.0f);
  const glm::mat4 clip = cam.projection * cam.view;
  std::vector<glm::vec2> window(s.positions.size());
  std::vector<std::uint32_t> kept(indices.size());
  projectForCulling(s.positions.data(), s.positions.size(), clip, glm::vec2(256.0f), window.data());
  std::size_t n = 0;
  const PixelCentres centres = pixelCentresOf(glm::vec2(256.0f));
  const PixelCentres* grid = state.range(0) == 3 ? &centres : nullptr;
  for (auto _ : state) {
    if (state.range(0) == 0 || state.range(0) == 2)
      projectForCulling(s.positions.data(), s.positions.size(), clip, glm::vec2(256.0f), window.data());
    if (state.range(0) != 0) n = keepFacing(window.data(), indices.data(), indices.size(), false, grid, kept.data());
    benchmark::DoNotOptimize(kept.data());
    benchmark::DoNotOptimize(window.data());
  }
  state.counters["vertices"] = double(s.positions.size());
  state.counters["triangles"] = double(indices.size() / 3);
  state.counters["kept"] = double(n / 3);
}
BENCHMARK(BM_CullBackFaces)->Arg(0)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
