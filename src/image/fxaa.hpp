// The edge-directed antialiasing filter of the renderer's FXAA pass
// (render/shaders.cpp, kFxaaFragment), on an image in memory. Offscreen
// frames are filtered here after the read-back instead of by a second
// llvmpipe pass: flat pixels cost a comparison instead of five texture taps,
// and the work splits over two threads. The two must stay in step:
// tests/image/fxaa_test.cpp holds this one to the shader's formula,
// tests/render/fxaa_test.cpp to the GL pass on the default head.
#pragma once

#include <cstdint>
#include <vector>

#include "image/image.hpp"

namespace facsrig::image {

// Half-open pixel rectangle, rows counted from the top.
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

// Filters `rect` of an image in two steps that each split by rows, so two
// threads can share them: snapshot(part, parts) copies the rectangle and
// its one-pixel border and their luma, filter(part, parts) writes the
// filtered pixels back. All snapshot parts must finish before any filter
// part starts. Pixels outside the rectangle are not touched.
class Fxaa {
 public:
  // Clamps the rectangle to the image.
  void begin(Image& image, PixelRect rect);
  void snapshot(int part, int parts);
  void filter(int part, int parts);

 private:
  Image* image_ = nullptr;
  PixelRect rect_{};      // clamped
  PixelRect source_{};    // rect_ grown by one pixel, clamped
  std::vector<std::uint8_t> rgba_;  // source_, 4 bytes a pixel
  std::vector<std::uint8_t> luma_;  // source_, a quick luma a pixel (fxaa.cpp)
};

}  // namespace facsrig::image
