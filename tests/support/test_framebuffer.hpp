// A colour and depth framebuffer of its own for tests that draw through
// Renderer::draw or drawImage with the context they have current; deleted
// with it.
#pragma once

#include "render/gl_api.hpp"

namespace facsrig::test {

class TestFramebuffer {
 public:
  TestFramebuffer(const render::GlApi& gl, int width, int height) : gl_(gl) {
    gl.GenRenderbuffers(2, buffers_);
    gl.BindRenderbuffer(GL_RENDERBUFFER, buffers_[0]);
    gl.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    gl.BindRenderbuffer(GL_RENDERBUFFER, buffers_[1]);
    gl.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
    gl.GenFramebuffers(1, &fbo_);
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, buffers_[0]);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, buffers_[1]);
  }
  ~TestFramebuffer() {
    gl_.DeleteFramebuffers(1, &fbo_);
    gl_.DeleteRenderbuffers(2, buffers_);
  }
  TestFramebuffer(const TestFramebuffer&) = delete;
  TestFramebuffer& operator=(const TestFramebuffer&) = delete;
  unsigned id() const { return fbo_; }

 private:
  const render::GlApi& gl_;
  unsigned fbo_ = 0, buffers_[2] = {0, 0};
};

}  // namespace facsrig::test
