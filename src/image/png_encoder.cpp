#include "image/png_encoder.hpp"

#include <libdeflate.h>

#include <cstdlib>
#include <memory>
#include <new>

namespace facsrig::image {

namespace {

void put32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(std::uint8_t(v >> shift));
}

// A chunk is its data's length, type, data and the CRC of type and data:
// beginChunk writes the type after room for the length, endChunk fills the
// length in and appends the CRC of whatever was appended in between.
std::size_t beginChunk(std::vector<std::uint8_t>& png, const char (&type)[5]) {
  const std::size_t start = png.size();
  put32(png, 0);
  png.insert(png.end(), type, type + 4);
  return start;
}

void endChunk(std::vector<std::uint8_t>& png, std::size_t start) {
  const std::size_t size = png.size() - start - 8;
  for (int i = 0; i < 4; ++i) png[start + std::size_t(i)] = std::uint8_t(std::uint32_t(size) >> (24 - 8 * i));
  put32(png, std::uint32_t(libdeflate_crc32(0, png.data() + start + 4, size + 4)));
}

int paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
}

// One row of `bpp`-byte pixels with its filter byte first; `above` is null
// on the first row. One loop per filter: a switch per byte costs a fifth of
// the encoding.
void filterRow(PngFilter f, std::size_t bpp, const std::uint8_t* row, const std::uint8_t* above, std::size_t n,
               std::uint8_t* out) {
  *out++ = std::uint8_t(f);
  const std::size_t first = n < bpp ? n : bpp;  // the first pixel has no left neighbour
  switch (f) {
    case PngFilter::None:
      for (std::size_t x = 0; x < n; ++x) out[x] = row[x];
      break;
    case PngFilter::Sub:
      for (std::size_t x = 0; x < first; ++x) out[x] = row[x];
      for (std::size_t x = bpp; x < n; ++x) out[x] = std::uint8_t(row[x] - row[x - bpp]);
      break;
    case PngFilter::Up:
      for (std::size_t x = 0; x < n; ++x) out[x] = std::uint8_t(row[x] - (above ? above[x] : 0));
      break;
    case PngFilter::Average:
      for (std::size_t x = 0; x < n; ++x) {
        const int a = x >= bpp ? row[x - bpp] : 0, b = above ? above[x] : 0;
        out[x] = std::uint8_t(row[x] - (a + b) / 2);
      }
      break;
    case PngFilter::Paeth:
      for (std::size_t x = 0; x < n; ++x) {
        const int a = x >= bpp ? row[x - bpp] : 0, b = above ? above[x] : 0, c = x >= bpp && above ? above[x - bpp] : 0;
        out[x] = std::uint8_t(row[x] - paeth(a, b, c));
      }
      break;
  }
}

bool opaque(const std::vector<std::uint8_t>& rgba) {
  std::uint8_t all = 0xff;
  for (std::size_t i = 3; i < rgba.size(); i += 4) all &= rgba[i];
  return all == 0xff;
}

// One row of RGBA pixels as RGB: their alpha bytes left out.
void rgbRow(const std::uint8_t* rgba, std::size_t width, std::uint8_t* rgb) {
  for (std::size_t x = 0; x < width; ++x, rgba += 4, rgb += 3) {
    rgb[0] = rgba[0];
    rgb[1] = rgba[1];
    rgb[2] = rgba[2];
  }
}

}  // namespace

bool encodePng(const Image& image, std::vector<std::uint8_t>& png, std::string* error, const PngSettings& settings) {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != std::size_t(image.width) * std::size_t(image.height) * 4)
    return fail("image is " + std::to_string(image.width) + "x" + std::to_string(image.height) + " with " +
                std::to_string(image.rgba.size()) + " bytes of pixels");
  if (settings.level < 0 || settings.level > 12)
    return fail("PNG compression level " + std::to_string(settings.level) + " is not 0-12");
  const int f = int(settings.filter);
  if (f < 0 || f > 4) return fail("PNG row filter " + std::to_string(f) + " is not 0-4");
  try {
    // A frame with no transparent pixel (every render over a backdrop) is
    // written as RGB: a quarter fewer bytes to filter and compress.
    const bool rgb = opaque(image.rgba);
    const std::size_t width = std::size_t(image.width), rows = std::size_t(image.height);
    const std::size_t bpp = rgb ? 3 : 4, stride = width * bpp;
    // Kept per thread (a sequence's encoder thread allocates them once), but
    // not after a frame larger than 64 MiB.
    thread_local std::vector<std::uint8_t> filtered, packed;
    filtered.resize(rows * (stride + 1));
    if (rgb) packed.resize(2 * stride);  // this row and the one above
    for (std::size_t y = 0; y < rows; ++y) {
      const std::uint8_t* row = &image.rgba[y * width * 4];
      const std::uint8_t* above = y ? &image.rgba[(y - 1) * width * 4] : nullptr;
      if (rgb) {
        std::uint8_t* here = &packed[(y % 2) * stride];
        rgbRow(row, width, here);
        row = here;
        above = y ? &packed[((y + 1) % 2) * stride] : nullptr;
      }
      filterRow(settings.filter, bpp, row, above, stride, &filtered[y * (stride + 1)]);
    }
    std::unique_ptr<libdeflate_compressor, decltype(&libdeflate_free_compressor)> c(
        libdeflate_alloc_compressor(settings.level), &libdeflate_free_compressor);
    if (!c) return fail("PNG encoder: out of memory");
    static const std::uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    png.assign(signature, signature + 8);
    std::size_t chunk = beginChunk(png, "IHDR");
    put32(png, std::uint32_t(image.width));
    put32(png, std::uint32_t(image.height));
    // 8 bits a channel, RGB (colour type 2) or RGBA (6), deflate, a filter
    // byte per row, not interlaced.
    png.insert(png.end(), {8, std::uint8_t(rgb ? 2 : 6), 0, 0, 0});
    endChunk(png, chunk);
    // The image is compressed straight into the IDAT chunk.
    chunk = beginChunk(png, "IDAT");
    const std::size_t data = png.size(), bound = libdeflate_zlib_compress_bound(c.get(), filtered.size());
    png.resize(data + bound);
    const std::size_t size = libdeflate_zlib_compress(c.get(), filtered.data(), filtered.size(), png.data() + data, bound);
    if (filtered.size() > (std::size_t(64) << 20)) {
      std::vector<std::uint8_t>().swap(filtered);
      std::vector<std::uint8_t>().swap(packed);
    }
    // One IDAT chunk holds at most 2^31 - 1 bytes (an 8192x8192 frame compresses to far less).
    if (size == 0 || size > 0x7fffffffu) return fail("PNG encoding failed: the compressed image does not fit");
    png.resize(data + size);
    endChunk(png, chunk);
    endChunk(png, beginChunk(png, "IEND"));
    return true;
  } catch (const std::bad_alloc&) {
    return fail("PNG encoder: out of memory for a " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                " image");
  }
}

}  // namespace facsrig::image
