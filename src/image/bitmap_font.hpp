// Built-in 5x7 bitmap font for labelling images and overlays without any font files.
#pragma once

#include <cstdint>
#include <string_view>

namespace facsrig::image {

struct Rgba8 {
  std::uint8_t r, g, b, a;
};

inline constexpr int kGlyphWidth = 6, kGlyphHeight = 8;  // character cell at scale 1, spacing included

// Draws ASCII text into an RGBA8 image (row 0 = top, 4 bytes per pixel, tightly packed),
// alpha-blending `color` over the image; clips at the edges; characters outside 32-126 draw as '?'.
// '\n' starts a new line. scale >= 1 enlarges each font pixel to scale x scale (smaller counts as 1).
void drawText(std::uint8_t* rgba, int width, int height, int x, int y, std::string_view text, Rgba8 color,
              int scale = 1);

// Width in pixels of the longest line, counting the spacing column after its last character.
int textWidth(std::string_view text, int scale = 1);

}  // namespace facsrig::image
