// A plain RGBA8 image in memory, with PNG file output and input; no GPU involved.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "image/bitmap_font.hpp"

namespace facsrig::image {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // row 0 = top, 4 bytes per pixel, tightly packed
};

// Alpha-blends `color` over the w x h rectangle at (x, y), clipped to the image.
void fillRect(Image& image, int x, int y, int w, int h, Rgba8 color);

struct PngSettings;  // image/png_encoder.hpp

// Writes an 8-bit PNG: RGB when every pixel's alpha is 255, RGBA otherwise.
// Identical images give byte-identical files. On failure returns
// false and sets *error (if given) to "<path>: cannot write: <reason>". The first form
// uses the encoder's fast defaults.
bool writePng(const Image& image, const std::string& path, std::string* error);
bool writePng(const Image& image, const std::string& path, std::string* error, const PngSettings& settings);

// Reads a PNG as RGBA8 (any PNG colour type is converted). On failure returns nullopt and
// sets *error (if given) to "<path>: <reason>".
std::optional<Image> readPng(const std::string& path, std::string* error);

}  // namespace facsrig::image
