// A current OpenGL 3.3 core context and the GL entry points loaded through
// it. Two providers: OsMesaContext (offscreen, CPU) and SdlWindow (a window).
#pragma once

#include "render/gl_api.hpp"

namespace facsrig::render {

class GlContext {
 public:
  virtual ~GlContext() = default;
  virtual const GlApi& gl() const = 0;
  // Framebuffer that ends up on screen (0 for a window); offscreen: none (0).
  virtual unsigned defaultFramebuffer() const { return 0; }
};

}  // namespace facsrig::render
