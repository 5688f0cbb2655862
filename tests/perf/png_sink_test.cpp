// Our PNGs (image/png_encoder, libdeflate) decode to exactly the frame at
// every level and filter; the pipelined PNG directory sink writes every frame
// in order, and the first file it cannot write stops the sequence: its error
// names the file and no later frame reaches the disk.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <random>
#include <fstream>

#include "session/frame_sink.hpp"
#include "session/png_directory_sink.hpp"
#include "image/png_encoder.hpp"

namespace facsrig::test {
using namespace facsrig::image;
using namespace facsrig::session;
namespace {

namespace fs = std::filesystem;

Image pattern(int w, int h, int seed) {
  Image img;
  img.width = w;
  img.height = h;
  img.rgba.resize(std::size_t(w) * std::size_t(h) * 4);
  for (std::size_t i = 0; i < img.rgba.size(); ++i) img.rgba[i] = std::uint8_t((i * 31 + std::size_t(seed) * 17) ^ (i >> 7));
  return img;
}

fs::path freshDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("facsrig_perf_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

TEST(PngEncoder, DecodesToTheSamePixelsAtEveryLevelAndFilter) {
  const Image img = pattern(67, 33, 1);
  const fs::path dir = freshDir("levels");
  fs::create_directories(dir);
  for (int level : {0, 1, 6, 12})
    for (PngFilter filter : {PngFilter::None, PngFilter::Sub, PngFilter::Up, PngFilter::Average, PngFilter::Paeth}) {
      std::vector<std::uint8_t> png;
      std::string error;
      ASSERT_TRUE(encodePng(img, png, &error, {level, filter})) << error;
      std::vector<std::uint8_t> again;
      ASSERT_TRUE(encodePng(img, again, &error, {level, filter}));
      EXPECT_EQ(png, again) << "deterministic";
      // Decoded by another library (stb), every pixel comes back.
      const std::string path = (dir / ("l" + std::to_string(level) + "f" + std::to_string(int(filter)) + ".png")).string();
      {
        std::ofstream out(path, std::ios::binary);
        out.write(reinterpret_cast<const char*>(png.data()), std::streamsize(png.size()));
        ASSERT_TRUE(out.good()) << path;
      }
      auto back = readPng(path, &error);
      ASSERT_TRUE(back) << "level " << level << ", filter " << int(filter) << ": " << error;
      EXPECT_EQ(back->width, 67);
      EXPECT_EQ(back->height, 33);
      EXPECT_TRUE(back->rgba == img.rgba) << "level " << level << ", filter " << int(filter);
    }
  const std::string path = (dir / "a.png").string();
  std::string error;
  ASSERT_TRUE(writePng(img, path, &error)) << error;
  auto back = readPng(path, &error);
  ASSERT_TRUE(back) << error;
  EXPECT_TRUE(back->rgba == img.rgba);
  fs::remove_all(dir);
}

// An independent reading of our PNGs, for level 0 (deflate's stored blocks,
// which need no inflater): chunk layout and CRCs (a table-driven CRC-32 of
// our own), the IHDR fields, IEND's exact bytes, the zlib stream's Adler-32,
// and the rows unfiltered back into pixels. Returns the pixels or fails.
std::uint32_t crc32Of(const std::uint8_t* p, std::size_t n) {
  std::uint32_t table[256];
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = c & 1 ? 0xedb88320u ^ (c >> 1) : c >> 1;
    table[i] = c;
  }
  std::uint32_t c = 0xffffffffu;
  for (std::size_t i = 0; i < n; ++i) c = table[(c ^ p[i]) & 0xff] ^ (c >> 8);
  return c ^ 0xffffffffu;
}

std::uint32_t be32(const std::uint8_t* p) {
  return std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 | p[3];
}

// Pixels come back as RGBA whatever the file's colour type (RGB: alpha 255).
std::vector<std::uint8_t> readStoredPng(const std::vector<std::uint8_t>& png, int w, int h) {
  static const std::uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  EXPECT_EQ(std::memcmp(png.data(), signature, 8), 0);
  std::vector<std::uint8_t> idat;
  std::vector<std::string> order;
  std::size_t bpp = 0;
  for (std::size_t at = 8; at + 12 <= png.size();) {
    const std::uint32_t n = be32(&png[at]);
    const std::string type(reinterpret_cast<const char*>(&png[at + 4]), 4);
    EXPECT_LE(at + 12 + n, png.size()) << type;
    EXPECT_EQ(be32(&png[at + 8 + n]), crc32Of(&png[at + 4], n + 4)) << type << " CRC";
    if (type == "IHDR") {
      EXPECT_EQ(n, 13u);
      EXPECT_EQ(be32(&png[at + 8]), std::uint32_t(w));
      EXPECT_EQ(be32(&png[at + 12]), std::uint32_t(h));
      const std::uint8_t type = png[at + 17];
      EXPECT_TRUE(type == 2 || type == 6) << int(type);
      bpp = type == 2 ? 3 : 4;
      EXPECT_EQ(std::vector<std::uint8_t>(&png[at + 16], &png[at + 21]), (std::vector<std::uint8_t>{8, type, 0, 0, 0}));
    }
    if (type == "IDAT") idat.insert(idat.end(), &png[at + 8], &png[at + 8 + n]);
    order.push_back(type);
    at += 12 + n;
  }
  EXPECT_EQ(order, (std::vector<std::string>{"IHDR", "IDAT", "IEND"}));
  static const std::uint8_t iend[12] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xae, 0x42, 0x60, 0x82};
  EXPECT_EQ(std::memcmp(&png[png.size() - 12], iend, 12), 0);
  // zlib: header, stored blocks (BTYPE 00: LEN, ~LEN, bytes), Adler-32.
  std::vector<std::uint8_t> raw;
  EXPECT_EQ((idat[0] * 256 + idat[1]) % 31, 0);
  std::size_t at = 2;
  for (bool last = false; !last && at + 5 <= idat.size();) {
    last = idat[at] & 1;
    EXPECT_EQ((idat[at] >> 1) & 3, 0) << "a stored block";
    const std::size_t len = idat[at + 1] | idat[at + 2] << 8, nlen = idat[at + 3] | idat[at + 4] << 8;
    EXPECT_EQ(len ^ 0xffff, nlen);
    raw.insert(raw.end(), &idat[at + 5], &idat[at + 5 + len]);
    at += 5 + len;
  }
  std::uint32_t a = 1, b = 0;
  for (std::uint8_t byte : raw) a = (a + byte) % 65521, b = (b + a) % 65521;
  EXPECT_EQ(be32(&idat[at]), b << 16 | a) << "Adler-32";
  // Unfilter (PNG 9.2).
  if (bpp == 0) return {};
  const std::size_t stride = std::size_t(w) * bpp;
  EXPECT_EQ(raw.size(), std::size_t(h) * (stride + 1));
  if (raw.size() != std::size_t(h) * (stride + 1)) return {};
  std::vector<std::uint8_t> px(std::size_t(h) * stride);
  for (std::size_t y = 0; y < std::size_t(h); ++y) {
    const std::uint8_t f = raw[y * (stride + 1)];
    for (std::size_t x = 0; x < stride; ++x) {
      const int ra = x >= bpp ? px[y * stride + x - bpp] : 0, rb = y ? px[(y - 1) * stride + x] : 0,
                rc = x >= bpp && y ? px[(y - 1) * stride + x - bpp] : 0;
      const int p = ra + rb - rc, pa = std::abs(p - ra), pb = std::abs(p - rb), pc = std::abs(p - rc);
      const int pred = f == 0 ? 0 : f == 1 ? ra : f == 2 ? rb : f == 3 ? (ra + rb) / 2
                               : pa <= pb && pa <= pc ? ra : pb <= pc ? rb : rc;
      px[y * stride + x] = std::uint8_t(raw[y * (stride + 1) + 1 + x] + pred);
    }
  }
  if (bpp == 4) return px;
  std::vector<std::uint8_t> rgba;
  for (std::size_t i = 0; i < px.size(); i += 3) rgba.insert(rgba.end(), {px[i], px[i + 1], px[i + 2], 0xff});
  return rgba;
}

// The colour type in a PNG's IHDR (2 RGB, 6 RGBA).
int colourType(const std::vector<std::uint8_t>& png) { return png.size() > 25 ? png[25] : -1; }

// Random pixels, and the same with every alpha at 255 (written as RGB).
TEST(PngEncoder, StoredPngsReadBackByAnIndependentReader) {
  std::mt19937 rng(11);
  for (bool opaque : {false, true})
    for (auto [w, h] : {std::pair{1, 1}, std::pair{1, 5}, std::pair{5, 1}, std::pair{31, 17}, std::pair{300, 2}}) {
      Image noise;
      noise.width = w;
      noise.height = h;
      for (int i = 0; i < w * h * 4; ++i) noise.rgba.push_back(opaque && i % 4 == 3 ? 0xff : std::uint8_t(rng()));
      if (!opaque) noise.rgba[3] = 0x7f;  // at least one pixel not opaque
      for (PngFilter filter : {PngFilter::None, PngFilter::Sub, PngFilter::Up, PngFilter::Average, PngFilter::Paeth}) {
        std::vector<std::uint8_t> png;
        std::string error;
        ASSERT_TRUE(encodePng(noise, png, &error, {0, filter})) << error;
        EXPECT_EQ(colourType(png), opaque ? 2 : 6) << w << "x" << h;
        EXPECT_TRUE(readStoredPng(png, w, h) == noise.rgba) << w << "x" << h << ", filter " << int(filter);
      }
    }
}

// Opaque frames are written without their alpha bytes: smaller, and stb
// reads them back to the same pixels.
TEST(PngEncoder, OpaqueFramesAreWrittenAsRgb) {
  Image img = pattern(67, 33, 2);
  Image opaque = img;
  for (std::size_t i = 3; i < opaque.rgba.size(); i += 4) opaque.rgba[i] = 0xff;
  std::vector<std::uint8_t> rgba, rgb;
  std::string error;
  ASSERT_TRUE(encodePng(img, rgba, &error, {0, PngFilter::None})) << error;
  ASSERT_TRUE(encodePng(opaque, rgb, &error, {0, PngFilter::None})) << error;
  EXPECT_EQ(colourType(rgba), 6);
  EXPECT_EQ(colourType(rgb), 2);
  // Stored: exactly the rows' bytes, a filter byte each, and the same framing.
  EXPECT_EQ(rgba.size() - rgb.size(), std::size_t(67) * 33);
  const fs::path dir = freshDir("rgb");
  fs::create_directories(dir);
  const std::string path = (dir / "opaque.png").string();
  ASSERT_TRUE(writePng(opaque, path, &error)) << error;
  auto back = readPng(path, &error);
  ASSERT_TRUE(back) << error;
  EXPECT_TRUE(back->rgba == opaque.rgba);
  fs::remove_all(dir);
}

TEST(PngEncoder, RefusesSettingsOutOfRange) {
  const Image img = pattern(4, 4, 0);
  std::vector<std::uint8_t> png;
  std::string error;
  EXPECT_FALSE(encodePng(img, png, &error, {13, PngFilter::Sub}));
  EXPECT_NE(error.find("level 13"), std::string::npos) << error;
  EXPECT_FALSE(encodePng(img, png, &error, {1, PngFilter(9)}));
  EXPECT_NE(error.find("filter 9"), std::string::npos) << error;
}

TEST(PngEncoder, RefusesInconsistentImages) {
  Image bad = pattern(4, 4, 0);
  bad.rgba.pop_back();
  std::vector<std::uint8_t> png;
  std::string error;
  EXPECT_FALSE(encodePng(bad, png, &error));
  EXPECT_NE(error.find("4x4"), std::string::npos) << error;
}

TEST(PngDirectorySink, WritesEveryFrameInOrder) {
  const fs::path dir = freshDir("order");
  std::string error;
  auto sink = makePngDirectorySink(dir.string(), 12, &error);
  ASSERT_TRUE(sink) << error;
  for (int f = 0; f < 12; ++f) ASSERT_TRUE(sink->write(pattern(40, 30, f), &error)) << error;
  ASSERT_TRUE(sink->finish(&error)) << error;
  for (int f = 0; f < 12; ++f) {
    auto img = readPng((dir / pngFrameName(std::uint64_t(f), 12)).string(), &error);
    ASSERT_TRUE(img) << error;
    EXPECT_TRUE(img->rgba == pattern(40, 30, f).rgba) << "frame " << f;
  }
  fs::remove_all(dir);
}

TEST(PngDirectorySink, StopsAtTheFirstFileItCannotWrite) {
  const fs::path dir = freshDir("fail");
  fs::create_directories(dir / pngFrameName(3, 10));  // a directory where frame 3 goes: it cannot be opened
  std::string error;
  auto sink = makePngDirectorySink(dir.string(), 10, &error);
  ASSERT_TRUE(sink) << error;
  bool refused = false;
  for (int f = 0; f < 10 && !refused; ++f) refused = !sink->write(pattern(16, 16, f), &error);
  if (refused) {
    EXPECT_NE(error.find("frame_000003.png"), std::string::npos) << error;
  }
  std::string finishError;
  EXPECT_FALSE(sink->finish(&finishError));
  EXPECT_NE(finishError.find("frame_000003.png: cannot write"), std::string::npos) << finishError;
  for (int f = 0; f < 3; ++f) EXPECT_TRUE(fs::is_regular_file(dir / pngFrameName(std::uint64_t(f), 10))) << f;
  for (int f = 4; f < 10; ++f) EXPECT_FALSE(fs::exists(dir / pngFrameName(std::uint64_t(f), 10))) << f;
  std::string late;
  EXPECT_FALSE(sink->write(pattern(16, 16, 0), &late));  // finished sinks refuse frames
  fs::remove_all(dir);
}

TEST(PngDirectorySink, OneFrameQueueStillWritesEverything) {
  // One-frame queue: write() blocks until the encoder takes the frame; none is lost.
  const fs::path dir = freshDir("bounded");
  fs::create_directories(dir);
  PngDirectorySink sink(dir.string(), 5, 1);
  std::string error;
  for (int f = 0; f < 5; ++f) ASSERT_TRUE(sink.write(pattern(300, 200, f), &error)) << error;
  ASSERT_TRUE(sink.finish(&error)) << error;
  for (int f = 0; f < 5; ++f) EXPECT_TRUE(fs::is_regular_file(dir / pngFrameName(std::uint64_t(f), 5)));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace facsrig::test
