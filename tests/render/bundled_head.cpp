#include "bundled_head.hpp"

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "model/gltf_loader.hpp"
#include "support/test_framebuffer.hpp"

namespace facsrig::test {

std::string assetsDir() {
  const char* env = std::getenv("FACSRIG_ASSETS");
  return env && *env ? env : FACSRIG_SOURCE_ASSETS;
}

std::string bundledHeadPath() { return assetsDir() + "/face/face.glb"; }

const model::Model* bundledHead() {
  static const std::unique_ptr<const model::Model> head = []() -> std::unique_ptr<const model::Model> {
    if (!std::filesystem::exists(bundledHeadPath())) return nullptr;
    auto loaded = model::loadModel(bundledHeadPath());
    if (auto* e = std::get_if<std::string>(&loaded)) throw std::runtime_error(*e);
    return std::make_unique<const model::Model>(std::get<model::Model>(std::move(loaded)));
  }();
  return head.get();
}

std::unique_ptr<render::OffscreenRenderer> offscreenRenderer(const model::Model& m, int width, int height,
                                                             render::CameraView view, render::Antialiasing aa) {
  auto made = render::OffscreenRenderer::create(m, core::RigProfile::permissive(), {width, height, view, aa, true});
  if (auto* e = std::get_if<std::string>(&made)) throw std::runtime_error(*e);
  return std::move(std::get<std::unique_ptr<render::OffscreenRenderer>>(made));
}

render::ModelPose posedHead(const model::Model& head, int stride) {
  render::ModelPose posed = render::restPose(head);
  for (std::size_t t = 0; t < posed.weights[0].size(); ++t)
    posed.weights[0][t] = float((t * std::size_t(stride)) % 10) * 0.1f;
  return posed;
}

image::Image drawnByRenderer(render::OffscreenRenderer& r, const render::Camera& camera, int w, int h,
                             render::Antialiasing aa) {
  const TestFramebuffer target(r.glApi(), w, h);
  std::string error;
  image::Image out;
  if (!r.renderer().draw(camera, w, h, target.id(), aa, &error)) throw std::runtime_error(error);
  out.width = w, out.height = h;
  r.renderer().readPixels(target.id(), w, h, out.rgba);
  return out;
}

}  // namespace facsrig::test
