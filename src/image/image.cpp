#include "image/image.hpp"

#include "image/png_encoder.hpp"

#include <stb_image.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>

namespace facsrig::image {
namespace {

bool fail(std::string* error, std::string message) {
  if (error != nullptr) *error = std::move(message);
  return false;
}

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

std::uint8_t blendChannel(std::uint8_t src, std::uint8_t dst, unsigned alpha) {
  return static_cast<std::uint8_t>((src * alpha + dst * (255u - alpha) + 127u) / 255u);
}

bool sizeIsConsistent(const Image& image) {
  return image.width > 0 && image.height > 0 &&
         image.rgba.size() == static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4u;
}

}  // namespace

void fillRect(Image& image, int x, int y, int w, int h, Rgba8 color) {
  if (!sizeIsConsistent(image) || w <= 0 || h <= 0 || color.a == 0) return;
  // 64-bit so x + w cannot overflow before clipping.
  const std::int64_t x0 = std::max<std::int64_t>(x, 0), x1 = std::min<std::int64_t>(std::int64_t{x} + w, image.width);
  const std::int64_t y0 = std::max<std::int64_t>(y, 0), y1 = std::min<std::int64_t>(std::int64_t{y} + h, image.height);
  const unsigned a = color.a;
  for (std::int64_t py = y0; py < y1; ++py) {
    for (std::int64_t px = x0; px < x1; ++px) {
      std::uint8_t* p = image.rgba.data() + (py * image.width + px) * 4;
      p[0] = blendChannel(color.r, p[0], a);
      p[1] = blendChannel(color.g, p[1], a);
      p[2] = blendChannel(color.b, p[2], a);
      p[3] = static_cast<std::uint8_t>(a + (p[3] * (255u - a) + 127u) / 255u);
    }
  }
}

bool writePng(const Image& image, const std::string& path, std::string* error) {
  return writePng(image, path, error, PngSettings{});
}

bool writePng(const Image& image, const std::string& path, std::string* error, const PngSettings& settings) {
  const std::string prefix = path + ": cannot write: ";
  if (!sizeIsConsistent(image))
    return fail(error, prefix + "image is " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                           " with " + std::to_string(image.rgba.size()) + " bytes of pixels");
  if (image.width > std::numeric_limits<int>::max() / 4) return fail(error, prefix + "image is too wide");
  // Encode in memory first so a file is only created for a complete PNG, and file errors
  // can be reported with errno.
  std::vector<std::uint8_t> png;
  std::string why;
  if (!encodePng(image, png, &why, settings)) return fail(error, prefix + why);
  errno = 0;
  File file(std::fopen(path.c_str(), "wb"));
  if (!file) return fail(error, prefix + std::strerror(errno));
  const bool written = std::fwrite(png.data(), 1, png.size(), file.get()) == png.size();
  const int writeErrno = errno;
  const bool closed = std::fclose(file.release()) == 0;
  const int closeErrno = errno;
  if (!written || !closed) {
    std::remove(path.c_str());  // no truncated PNG left behind
    return fail(error, prefix + std::strerror(!written ? writeErrno : closeErrno));
  }
  return true;
}

std::optional<Image> readPng(const std::string& path, std::string* error) {
  errno = 0;
  File file(std::fopen(path.c_str(), "rb"));
  if (!file) {
    fail(error, path + ": cannot read: " + std::strerror(errno));
    return std::nullopt;
  }
  std::vector<std::uint8_t> bytes;
  std::uint8_t buffer[65536];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, file.get())) > 0) {
    bytes.insert(bytes.end(), buffer, buffer + n);
    if (bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
      fail(error, path + ": cannot read: file is too large");
      return std::nullopt;
    }
  }
  if (std::ferror(file.get())) {
    fail(error, path + ": cannot read: " + std::strerror(errno));
    return std::nullopt;
  }
  static constexpr std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() < sizeof kSignature || !std::equal(std::begin(kSignature), std::end(kSignature), bytes.begin())) {
    fail(error, path + ": not a PNG file (bad signature at byte 0)");
    return std::nullopt;
  }
  int w = 0, h = 0, channels = 0;
  stbi_uc* pixels = stbi_load_from_memory(bytes.data(), static_cast<int>(bytes.size()), &w, &h, &channels, 4);
  if (pixels == nullptr) {
    const char* reason = stbi_failure_reason();
    fail(error, path + ": cannot decode PNG: " + (reason != nullptr ? reason : "unknown error"));
    return std::nullopt;
  }
  Image image;
  image.width = w;
  image.height = h;
  image.rgba.assign(pixels, pixels + static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4u);
  stbi_image_free(pixels);
  return image;
}

}  // namespace facsrig::image
