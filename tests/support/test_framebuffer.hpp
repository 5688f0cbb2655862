// A colour and depth framebuffer of its own for tests that draw through
// Renderer::draw or drawImage with the context they have current; deleted
// with it.
#pragma once

#include "render/colour_depth_target.hpp"
#include "render/gl_api.hpp"

namespace facsrig::test {

class TestFramebuffer {
 public:
  TestFramebuffer(const render::GlApi& gl, int width, int height, int samples = 0) : gl_(gl) {
    render::makeColourDepthTarget(gl, width, height, samples, target_);
  }
  ~TestFramebuffer() { render::freeColourDepthTarget(gl_, target_); }
  TestFramebuffer(const TestFramebuffer&) = delete;
  TestFramebuffer& operator=(const TestFramebuffer&) = delete;
  unsigned id() const { return target_.fbo; }

 private:
  const render::GlApi& gl_;
  render::ColourDepthTarget target_;
};

}  // namespace facsrig::test
