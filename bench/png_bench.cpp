// PNG encoding of one real frame (the bundled head, 512x512, FXAA, every third target at 0.6)
// per libdeflate level and row filter, and stb_image_write's for reference:
// time per frame and bytes per frame, to pick encodePng's defaults
// (docs/rendering.md).
#include <benchmark/benchmark.h>
#include <stb_image_write.h>

#include <memory>

#include "render/offscreen_renderer.hpp"
#include "image/png_encoder.hpp"
#include "app/render_setup.hpp"

using namespace facsrig;
using namespace facsrig::core;
using namespace facsrig::render;
using namespace facsrig::image;
using namespace facsrig::app;

namespace {

const Image& frame() {
  static const Image image = [] {
    Image img;
    auto loaded = loadCharacter("", "");
    if (std::get_if<std::string>(&loaded)) return img;
    auto& ch = std::get<LoadedCharacter>(loaded);
    render::OffscreenOptions o;
    o.width = o.height = 512;
    auto created = render::OffscreenRenderer::create(std::move(ch.model), std::move(ch.profile), o);
    if (std::get_if<std::string>(&created)) return img;
    auto& r = *std::get<std::unique_ptr<render::OffscreenRenderer>>(created);
    render::ModelPose pose = render::restPose(r.model());
    for (auto& mesh : pose.weights)
      for (std::size_t t = 0; t < mesh.size(); ++t) mesh[t] = t % 3 == 0 ? 0.6f : 0.0f;  // a mixed expression
    r.renderPose(pose, img);
    return img;
  }();
  return image;
}

void encode(benchmark::State& state) {
  const Image& img = frame();
  if (img.rgba.empty()) {
    state.SkipWithError("cannot render the bundled head");
    return;
  }
  PngSettings s;
  s.level = int(state.range(0));
  s.filter = PngFilter(state.range(1));
  std::vector<std::uint8_t> png;
  for (auto _ : state) {
    std::string error;
    if (!encodePng(img, png, &error, s)) state.SkipWithError(error.c_str());
    benchmark::DoNotOptimize(png.data());
  }
  state.counters["bytes"] = double(png.size());
}

void appendBytes(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(context);
  out->insert(out->end(), static_cast<std::uint8_t*>(data), static_cast<std::uint8_t*>(data) + size);
}

// The first encoder facsrig used (stb_image_write, zlib level 8, per-row
// filter search), given the frame as RGB as encodePng writes an opaque one.
void encodeStb(benchmark::State& state) {
  const Image& img = frame();
  if (img.rgba.empty()) {
    state.SkipWithError("cannot render the bundled head");
    return;
  }
  std::vector<std::uint8_t> rgb;
  for (std::size_t i = 0; i < img.rgba.size(); i += 4) rgb.insert(rgb.end(), {img.rgba[i], img.rgba[i + 1], img.rgba[i + 2]});
  std::vector<std::uint8_t> png;
  for (auto _ : state) {
    png.clear();
    stbi_write_png_to_func(appendBytes, &png, img.width, img.height, 3, rgb.data(), img.width * 3);
    benchmark::DoNotOptimize(png.data());
  }
  state.counters["bytes"] = double(png.size());
}

}  // namespace

BENCHMARK(encodeStb)->Unit(benchmark::kMillisecond);
// Filters: 0 none, 1 sub, 2 up, 3 average, 4 paeth.
BENCHMARK(encode)->ArgsProduct({{1, 2, 3, 6}, {0, 1, 2, 3, 4}})->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
