// Bitmap font drawing and PNG input/output, on real images and real files.
#include <gtest/gtest.h>

#include <unistd.h>

#include <climits>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include "image/bitmap_font.hpp"
#include "image/image.hpp"

namespace facsrig {
using namespace facsrig::image;
namespace {

constexpr Rgba8 kInk{200, 40, 10, 255};
constexpr Rgba8 kPaper{0, 0, 0, 255};

Image makeImage(int w, int h, Rgba8 fill) {
  Image image;
  image.width = w;
  image.height = h;
  image.rgba.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4u);
  fillRect(image, 0, 0, w, h, fill);
  return image;
}

const std::uint8_t* pixel(const Image& image, int x, int y) {
  return image.rgba.data() + (static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) +
                              static_cast<std::size_t>(x)) * 4u;
}

bool isColor(const Image& image, int x, int y, Rgba8 c) {
  const std::uint8_t* p = pixel(image, x, y);
  return p[0] == c.r && p[1] == c.g && p[2] == c.b && p[3] == c.a;
}

void draw(Image& image, int x, int y, std::string_view text, Rgba8 color = kInk, int scale = 1) {
  drawText(image.rgba.data(), image.width, image.height, x, y, text, color, scale);
}

// Every pixel is either paper or ink (opaque ink over opaque paper gives nothing in between).
int countInk(const Image& image) {
  int count = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) count += isColor(image, x, y, kInk) ? 1 : 0;
  return count;
}

// A fresh directory per test, removed afterwards.
class TempDir {
 public:
  TempDir() {
    path_ = std::filesystem::temp_directory_path() /
            ("facsrig_image_test_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

std::vector<char> fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(BitmapFont, TextDrawsInkOnlyInsideItsBox) {
  Image image = makeImage(80, 30, kPaper);
  const int x = 7, y = 9;
  const std::string text = "Hg 12%";
  draw(image, x, y, text);
  const int right = x + textWidth(text), bottom = y + kGlyphHeight;
  int inside = 0;
  for (int py = 0; py < image.height; ++py) {
    for (int px = 0; px < image.width; ++px) {
      const bool inBox = px >= x && px < right && py >= y && py < bottom;
      if (inBox) {
        inside += isColor(image, px, py, kInk) ? 1 : 0;
        EXPECT_TRUE(isColor(image, px, py, kInk) || isColor(image, px, py, kPaper)) << px << "," << py;
      } else {
        EXPECT_TRUE(isColor(image, px, py, kPaper)) << "ink outside the text box at " << px << "," << py;
      }
    }
  }
  EXPECT_GT(inside, 40);
  // The left stroke of 'H' is a full column of ink from the top of the cell to the baseline.
  for (int r = 0; r < 7; ++r) EXPECT_TRUE(isColor(image, x, y + r, kInk)) << "row " << r;
  // The spacing column after each character stays empty.
  for (int c = 0; c < static_cast<int>(text.size()); ++c)
    for (int r = 0; r < kGlyphHeight; ++r) EXPECT_TRUE(isColor(image, x + c * kGlyphWidth + 5, y + r, kPaper));
}

TEST(BitmapFont, AllPrintableGlyphsAreDistinctAndSpaceIsEmpty) {
  std::set<std::vector<std::uint8_t>> patterns;
  for (int code = 32; code <= 126; ++code) {
    Image image = makeImage(kGlyphWidth, kGlyphHeight, kPaper);
    draw(image, 0, 0, std::string(1, static_cast<char>(code)));
    if (code == ' ') {
      EXPECT_EQ(countInk(image), 0);
    } else {
      EXPECT_GT(countInk(image), 0) << "glyph '" << static_cast<char>(code) << "' is empty";
    }
    EXPECT_TRUE(patterns.insert(image.rgba).second) << "glyph '" << static_cast<char>(code) << "' repeats another";
  }
  EXPECT_EQ(patterns.size(), 95u);
}

TEST(BitmapFont, CharactersOutsidePrintableAsciiDrawAsQuestionMark) {
  Image question = makeImage(kGlyphWidth, kGlyphHeight, kPaper);
  draw(question, 0, 0, "?");
  for (char ch : {'\t', '\x7f', '\x01', static_cast<char>(0xC3)}) {
    Image image = makeImage(kGlyphWidth, kGlyphHeight, kPaper);
    draw(image, 0, 0, std::string(1, ch));
    EXPECT_EQ(image.rgba, question.rgba) << "code " << static_cast<int>(static_cast<unsigned char>(ch));
  }
}

TEST(BitmapFont, NewlineStartsALineBelowAtTheSameX) {
  Image twoLines = makeImage(40, 20, kPaper);
  draw(twoLines, 3, 2, "AB\nC");
  Image separate = makeImage(40, 20, kPaper);
  draw(separate, 3, 2, "AB");
  draw(separate, 3, 2 + kGlyphHeight, "C");
  EXPECT_EQ(twoLines.rgba, separate.rgba);
}

TEST(BitmapFont, ClippingMatchesTheVisiblePartAndStaysInBounds) {
  // Drawn into a larger canvas at (20, 20), the text is the reference; drawn at negative
  // and far positions into a small image it must show exactly the overlapping part.
  const std::string text = "Clip#%\nmo[]";
  Image big = makeImage(100, 60, kPaper);
  draw(big, 20, 20, text, kInk, 2);
  const int w = 24, h = 14;
  for (int ox : {-30, -7, -1, 0, 5, 19, 23, 24, 500}) {
    for (int oy : {-20, -3, 0, 6, 13, 14, 300}) {
      // Guard bytes on both sides of the image buffer catch writes out of bounds.
      std::vector<std::uint8_t> buffer(static_cast<std::size_t>(w * h * 4) + 2 * 64, 0xAB);
      std::uint8_t* pixels = buffer.data() + 64;
      for (int i = 0; i < w * h; ++i) {
        pixels[i * 4 + 0] = kPaper.r, pixels[i * 4 + 1] = kPaper.g, pixels[i * 4 + 2] = kPaper.b,
        pixels[i * 4 + 3] = kPaper.a;
      }
      drawText(pixels, w, h, ox, oy, text, kInk, 2);
      for (int i = 0; i < 64; ++i) {
        ASSERT_EQ(buffer[static_cast<std::size_t>(i)], 0xAB) << ox << "," << oy;
        ASSERT_EQ(buffer[buffer.size() - 1 - static_cast<std::size_t>(i)], 0xAB) << ox << "," << oy;
      }
      for (int py = 0; py < h; ++py) {
        for (int px = 0; px < w; ++px) {
          const int bx = px - ox + 20, by = py - oy + 20;
          const bool inBig = bx >= 0 && bx < big.width && by >= 0 && by < big.height;
          const bool expectInk = inBig && isColor(big, bx, by, kInk);
          const std::uint8_t* p = pixels + (py * w + px) * 4;
          const bool ink = p[0] == kInk.r && p[1] == kInk.g && p[2] == kInk.b;
          ASSERT_EQ(ink, expectInk) << "origin " << ox << "," << oy << " pixel " << px << "," << py;
        }
      }
    }
  }
}

TEST(BitmapFont, ExtremeOriginsAndDegenerateImagesDoNothing) {
  Image image = makeImage(16, 16, kPaper);
  const std::vector<std::uint8_t> before = image.rgba;
  for (int v : {INT_MIN, INT_MIN + 1, INT_MAX - 3, INT_MAX}) {
    draw(image, v, 0, "Overflow?", kInk, 1000);
    draw(image, 0, v, "Overflow?\nline", kInk, 1000);
    draw(image, v, v, "x");
  }
  EXPECT_EQ(image.rgba, before);
  drawText(nullptr, 16, 16, 0, 0, "A", kInk);
  drawText(image.rgba.data(), 0, 16, 0, 0, "A", kInk);
  drawText(image.rgba.data(), 16, -1, 0, 0, "A", kInk);
  EXPECT_EQ(image.rgba, before);
}

TEST(BitmapFont, ScaleTwoDoublesEveryFontPixel) {
  const std::string text = "Ag,8";
  Image one = makeImage(textWidth(text), kGlyphHeight, kPaper);
  draw(one, 0, 0, text, kInk, 1);
  Image two = makeImage(textWidth(text, 2), kGlyphHeight * 2, kPaper);
  draw(two, 0, 0, text, kInk, 2);
  EXPECT_EQ(two.width, one.width * 2);
  for (int y = 0; y < two.height; ++y)
    for (int x = 0; x < two.width; ++x)
      ASSERT_EQ(isColor(two, x, y, kInk), isColor(one, x / 2, y / 2, kInk)) << x << "," << y;
  EXPECT_EQ(countInk(two), countInk(one) * 4);
}

TEST(BitmapFont, TextWidthIsTheLongestLine) {
  EXPECT_EQ(textWidth(""), 0);
  EXPECT_EQ(textWidth("abc"), 3 * kGlyphWidth);
  EXPECT_EQ(textWidth("ab\nlonger\nx"), 6 * kGlyphWidth);
  EXPECT_EQ(textWidth("ab\nlonger\nx", 3), 6 * kGlyphWidth * 3);
  EXPECT_EQ(textWidth("\n\n"), 0);
  EXPECT_EQ(textWidth("abcd\n"), 4 * kGlyphWidth);
  EXPECT_EQ(textWidth("AU12", 0), textWidth("AU12", 1));
}

TEST(BitmapFont, TranslucentInkBlendsOverTheImage) {
  Image image = makeImage(kGlyphWidth, kGlyphHeight, Rgba8{0, 0, 255, 255});
  draw(image, 0, 0, "|", Rgba8{255, 0, 0, 128});
  const std::uint8_t* p = pixel(image, 2, 0);  // the bar of '|' is column 2
  EXPECT_EQ(p[0], 128);
  EXPECT_EQ(p[1], 0);
  EXPECT_EQ(p[2], 127);
  EXPECT_EQ(p[3], 255);
  EXPECT_TRUE(isColor(image, 0, 0, Rgba8{0, 0, 255, 255}));
}

TEST(Image, FillRectClipsAndBlends) {
  Image image = makeImage(10, 8, Rgba8{10, 20, 30, 255});
  fillRect(image, -3, 6, 5, 100, Rgba8{250, 0, 0, 255});
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 10; ++x)
      EXPECT_EQ(isColor(image, x, y, Rgba8{250, 0, 0, 255}), x < 2 && y >= 6) << x << "," << y;
  fillRect(image, INT_MAX - 1, INT_MAX - 1, INT_MAX, INT_MAX, kInk);
  fillRect(image, INT_MIN, INT_MIN, INT_MAX, INT_MAX, kInk);  // ends just before -1, -1
  fillRect(image, 0, 0, 0, 5, kInk);
  EXPECT_EQ(countInk(image), 0);
  fillRect(image, 4, 4, 1, 1, Rgba8{0, 0, 0, 0});
  EXPECT_TRUE(isColor(image, 4, 4, Rgba8{10, 20, 30, 255}));
  Image broken;  // inconsistent sizes are ignored, not written past
  broken.width = 4;
  broken.height = 4;
  fillRect(broken, 0, 0, 4, 4, kInk);
  EXPECT_TRUE(broken.rgba.empty());
}

TEST(Image, PngRoundTripsExactly) {
  TempDir dir;
  Image image = makeImage(37, 21, Rgba8{0, 0, 0, 0});
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      fillRect(image, x, y, 1, 1,
               Rgba8{static_cast<std::uint8_t>(x * 7), static_cast<std::uint8_t>(y * 12),
                     static_cast<std::uint8_t>(x * y), static_cast<std::uint8_t>(255 - x - y)});
  draw(image, 1, 1, "AU12 3.5", Rgba8{255, 255, 255, 255});
  std::string error;
  const std::string path = dir.file("round.png");
  ASSERT_TRUE(writePng(image, path, &error)) << error;
  const auto back = readPng(path, &error);
  ASSERT_TRUE(back.has_value()) << error;
  EXPECT_EQ(back->width, image.width);
  EXPECT_EQ(back->height, image.height);
  EXPECT_EQ(back->rgba, image.rgba);
}

TEST(Image, WritingIntoAMissingDirectoryFailsNamingThePath) {
  TempDir dir;
  const std::string path = dir.file("no/such/dir/x.png");
  std::string error;
  EXPECT_FALSE(writePng(makeImage(4, 4, kInk), path, &error));
  EXPECT_EQ(error, path + ": cannot write: No such file or directory");
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_FALSE(writePng(makeImage(4, 4, kInk), path, nullptr));  // no error sink is fine
}

TEST(Image, WritingAnInconsistentImageFailsWithoutCreatingAFile) {
  TempDir dir;
  const std::string path = dir.file("bad.png");
  Image image;
  image.width = 3;
  image.height = 2;
  image.rgba.resize(7);
  std::string error;
  EXPECT_FALSE(writePng(image, path, &error));
  EXPECT_NE(error.find(path + ": cannot write: image is 3x2"), std::string::npos) << error;
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_FALSE(writePng(Image{}, path, &error));
}

TEST(Image, SameImageGivesIdenticalBytes) {
  TempDir dir;
  Image image = makeImage(64, 24, Rgba8{30, 60, 90, 255});
  draw(image, 2, 2, "Same bytes\nevery time", kInk);
  std::string error;
  ASSERT_TRUE(writePng(image, dir.file("a.png"), &error)) << error;
  ASSERT_TRUE(writePng(image, dir.file("b.png"), &error)) << error;
  const auto a = fileBytes(dir.file("a.png"));
  EXPECT_GT(a.size(), 8u);
  EXPECT_EQ(a, fileBytes(dir.file("b.png")));
}

TEST(Image, ReadPngReportsMissingAndInvalidFiles) {
  TempDir dir;
  std::string error;
  const std::string missing = dir.file("missing.png");
  EXPECT_FALSE(readPng(missing, &error).has_value());
  EXPECT_EQ(error, missing + ": cannot read: No such file or directory");

  const std::string text = dir.file("text.png");
  std::ofstream(text) << "not an image";
  EXPECT_FALSE(readPng(text, &error).has_value());
  EXPECT_EQ(error, text + ": not a PNG file (bad signature at byte 0)");

  // A real PNG cut short after its signature.
  std::string error2;
  ASSERT_TRUE(writePng(makeImage(8, 8, kInk), dir.file("whole.png"), &error2)) << error2;
  auto bytes = fileBytes(dir.file("whole.png"));
  bytes.resize(20);
  const std::string cut = dir.file("cut.png");
  std::ofstream(cut, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  EXPECT_FALSE(readPng(cut, &error).has_value());
  EXPECT_EQ(error.rfind(cut + ": cannot decode PNG: ", 0), 0u) << error;
}

}  // namespace
}  // namespace facsrig
