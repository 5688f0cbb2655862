// Fast PNG encoding: every row filtered alike (Sub by default: each byte
// minus the one a pixel to its left, which turns a smooth render into small
// numbers), compressed by libdeflate (Debian's libdeflate-dev). Measured on a
// 512x512 frame of the head (png_bench, docs/rendering.md): libdeflate's level
// 1 with Sub takes about 3.6 ms and 163 KB, where zlib's level 1 (through
// libspng, the encoder before) took 5.7-6.2 ms and 189 KB. Opaque frames go
// out as RGB: 140 KB, and 0.93x the time in paired runs.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "image/image.hpp"

namespace facsrig::image {

// PNG's row filters (the number is the filter byte each row starts with).
enum class PngFilter { None = 0, Sub = 1, Up = 2, Average = 3, Paeth = 4 };

struct PngSettings {
  int level = 1;  // libdeflate level: 0 (stored) to 12
  PngFilter filter = PngFilter::Sub;
};

// Encodes `image` (8-bit RGBA) into `png`: as RGB when every pixel is
// opaque, as RGBA otherwise. False with *error on failure.
bool encodePng(const Image& image, std::vector<std::uint8_t>& png, std::string* error,
               const PngSettings& settings = {});

}  // namespace facsrig::image
