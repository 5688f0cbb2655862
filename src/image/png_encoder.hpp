// Fast PNG encoding with libspng (Debian's libspng-dev). The zlib level and
// row filter were picked by measurement on facsrig frames (docs/rendering.md):
// level 1 with the Up filter is ~6x faster than stb's level 8 Paeth-style
// search and the files are about as large.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "image.hpp"

namespace facsrig {

struct PngSettings {
  int level = 1;             // zlib level 0-9
  int filter = 32;           // SPNG_FILTER_CHOICE_* bits (32: Up)
};

// Encodes `image` (8-bit RGBA) into `png`. False with *error on failure.
bool encodePng(const Image& image, std::vector<std::uint8_t>& png, std::string* error,
               const PngSettings& settings = {});

}  // namespace facsrig
