// Our PNGs (image/png_encoder, libdeflate) decode to exactly the frame at
// every level and filter; the pipelined PNG directory sink writes every frame
// in order, and the first file it cannot write stops the sequence: its error
// names the file and no later frame reaches the disk.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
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
