#include "bundled_head.hpp"

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "model/gltf_loader.hpp"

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

image::Image drawnByRenderer(render::OffscreenRenderer& r, const render::Camera& camera, int w, int h,
                             render::Antialiasing aa) {
  const render::GlApi& gl = r.glApi();
  unsigned fbo = 0, rb[2] = {0, 0};
  gl.GenRenderbuffers(2, rb);
  gl.BindRenderbuffer(GL_RENDERBUFFER, rb[0]);
  gl.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
  gl.BindRenderbuffer(GL_RENDERBUFFER, rb[1]);
  gl.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
  gl.GenFramebuffers(1, &fbo);
  gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[0]);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb[1]);
  std::string error;
  image::Image out;
  if (!r.renderer().draw(camera, w, h, fbo, aa, &error)) throw std::runtime_error(error);
  out.width = w, out.height = h;
  r.renderer().readPixels(fbo, w, h, out.rgba);
  gl.DeleteFramebuffers(1, &fbo);
  gl.DeleteRenderbuffers(2, rb);
  return out;
}

}  // namespace facsrig::test
