// Offscreen OpenGL 3.3 core through OSMesa (llvmpipe): rendering with no
// display and no GPU. The renderer draws into its own framebuffer objects.
#pragma once

#include <memory>
#include <string>

#include "render/gl_context.hpp"

namespace facsrig::render {

class OsMesaContext : public GlContext {
 public:
  // Creates and makes current a 3.3 core context on this thread; null with
  // a message when OSMesa cannot give one.
  static std::unique_ptr<OsMesaContext> create(std::string* error);
  ~OsMesaContext() override;
  const GlApi& gl() const override { return gl_; }
  std::string version() const;
  // Makes this context current on the calling thread (a no-op when it is):
  // with two contexts alive, each draws only while it is current.
  bool makeCurrent();

 private:
  OsMesaContext() = default;
  void* context_ = nullptr;
  unsigned char buffer_[4 * 4 * 4] = {};  // OSMesa needs a default buffer; 4x4 pixels
  GlApi gl_;
};

}  // namespace facsrig::render
