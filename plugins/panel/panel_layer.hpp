// The panel's pixels, kept between frames. Dear ImGui hands over the whole
// panel every frame; most frames it is the same as the last (nothing moved,
// no value changed), yet on llvmpipe drawing its thousands of small text
// triangles cost 3-6 ms a frame at 1280x720. So the draw data is drawn into
// a texture of its own only when it differs from the last drawn (compared
// byte for byte), and every frame composites that texture over the window,
// clipped to the rectangle the panel's vertices cover. The texture holds
// premultiplied colour (ImGui's blending accumulates alpha with ONE,
// ONE_MINUS_SRC_ALPHA), so compositing it is the same "over" as drawing the
// panel straight onto the frame, within 8-bit rounding.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "render/gl_api.hpp"

struct ImDrawData;

namespace facsrig::plugins::panel {

class PanelLayer {
 public:
  // With the window's GL context current: loads the entry points through
  // SDL and compiles the compositing program.
  bool open(std::string* error);
  void close();
  // Draws `data` over the framebuffer bound now (fbWidth x fbHeight pixels).
  // `fontGeneration` changes whenever the font atlas is rebuilt.
  void draw(ImDrawData* data, std::uint64_t fontGeneration);
  // How many times the draw data was drawn into the texture (for tests and
  // the frame-rate figures); `reuse(false)` draws it every frame, as before.
  std::uint64_t renders() const { return renders_; }
  void reuse(bool on) { reuse_ = on; }

 private:
  bool resize(int width, int height);
  void composite(int fbWidth, int fbHeight);

  render::GlApi gl_;
  bool open_ = false;
  unsigned program_ = 0, vao_ = 0, fbo_ = 0, texture_ = 0;
  int width_ = 0, height_ = 0;
  std::vector<std::uint8_t> drawn_, next_;  // the draw data last drawn, and this frame's
  int x0_ = 0, y0_ = 0, x1_ = 0, y1_ = 0;    // the panel's pixels, GL's rows (bottom first)
  bool valid_ = false;
  bool reuse_ = true;
  std::uint64_t renders_ = 0;
};

}  // namespace facsrig::plugins::panel
