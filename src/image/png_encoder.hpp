// Fast PNG encoding with libspng (Debian's libspng-dev). The zlib level and
// row filter were picked by measurement on facsrig frames (docs/rendering.md):
// zlib level 1 with the Sub filter encodes a 512x512 frame ~5x faster than
// stb_image_write did (7 vs 35 ms) into a file 5 % smaller.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "image/image.hpp"

namespace facsrig::image {

struct PngSettings {
  int level = 1;    // zlib level 0-9
  int filter = 16;  // SPNG_FILTER_CHOICE_* bits (16: Sub)
};

// Encodes `image` (8-bit RGBA) into `png`. False with *error on failure.
bool encodePng(const Image& image, std::vector<std::uint8_t>& png, std::string* error,
               const PngSettings& settings = {});

}  // namespace facsrig::image
