// The image FXAA against a plain transcription of the shader's formula, on
// images made to have flat areas, hard edges, noise and values near the
// flat threshold: the quick flat-pixel search must never change a result.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "image/fxaa.hpp"

namespace facsrig {
using namespace facsrig::image;
namespace {

Image blank(int w, int h) {
  Image im;
  im.width = w;
  im.height = h;
  im.rgba.assign(std::size_t(w) * std::size_t(h) * 4, 255);
  return im;
}

void put(Image& im, int x, int y, int r, int g, int b, int a = 255) {
  std::uint8_t* p = &im.rgba[(std::size_t(y) * std::size_t(im.width) + std::size_t(x)) * 4];
  p[0] = std::uint8_t(r), p[1] = std::uint8_t(g), p[2] = std::uint8_t(b), p[3] = std::uint8_t(a);
}

// kFxaaFragment (render/shaders.cpp) line by line, every pixel of `rect`
// computed, none skipped; mix(x, y, a) as x + a (y - x), as llvmpipe
// computes it (the spec's x (1 - a) + y a differs in the last bit).
Image oracle(const Image& in, PixelRect rect) {
  Image out = in;
  const auto at = [&](int x, int y) {
    x = std::clamp(x, 0, in.width - 1), y = std::clamp(y, 0, in.height - 1);
    const std::uint8_t* p = &in.rgba[(std::size_t(y) * std::size_t(in.width) + std::size_t(x)) * 4];
    return std::array<float, 3>{p[0] * (1.0f / 255.0f), p[1] * (1.0f / 255.0f), p[2] * (1.0f / 255.0f)};
  };
  const auto luma = [](const std::array<float, 3>& c) { return c[0] * 0.299f + c[1] * 0.587f + c[2] * 0.114f; };
  for (int y = std::max(rect.y0, 0); y < std::min(rect.y1, in.height); ++y)
    for (int x = std::max(rect.x0, 0); x < std::min(rect.x1, in.width); ++x) {
      const auto c = at(x, y), n = at(x, y - 1), s = at(x, y + 1), e = at(x + 1, y), w = at(x - 1, y);
      const float lc = luma(c), ln = luma(n), ls = luma(s), le = luma(e), lw = luma(w);
      const float lo = std::min({lc, ln, ls, le, lw}), range = std::max({lc, ln, ls, le, lw}) - lo;
      const bool vertical = std::fabs(ln + ls - 2.0f * lc) >= std::fabs(le + lw - 2.0f * lc);
      const float t = std::clamp((range - 0.04f) / 0.21f, 0.0f, 1.0f), amount = t * t * (3.0f - 2.0f * t) * 0.6f;
      std::uint8_t* o = &out.rgba[(std::size_t(y) * std::size_t(in.width) + std::size_t(x)) * 4];
      for (int k = 0; k < 3; ++k) {
        const float across = vertical ? (n[k] + s[k]) * 0.5f : (e[k] + w[k]) * 0.5f;
        const float soft = c[k] + amount * (across - c[k]);
        const float ring = (n[k] + s[k] + e[k] + w[k]) * 0.25f;
        const float f = soft + amount * 0.25f * (ring - soft);
        o[k] = std::uint8_t(std::clamp(f, 0.0f, 1.0f) * 255.0f + 0.5f);
      }
      o[3] = 255;
    }
  return out;
}

Image filtered(Image im, PixelRect rect, int parts) {
  Fxaa f;
  f.begin(im, rect);
  for (int p = 0; p < parts; ++p) f.snapshot(p, parts);
  for (int p = 0; p < parts; ++p) f.filter(p, parts);
  return im;
}

int differing(const Image& a, const Image& b) {
  int n = 0;
  for (std::size_t i = 0; i < a.rgba.size(); i += 4)
    n += a.rgba[i] != b.rgba[i] || a.rgba[i + 1] != b.rgba[i + 1] || a.rgba[i + 2] != b.rgba[i + 2] ||
         a.rgba[i + 3] != b.rgba[i + 3];
  return n;
}

// Soft noise with hard steps of every size around the flat threshold
// (0.04 of luma is about 10 levels of grey).
Image testCard(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  Image im = blank(w, h);
  std::uniform_int_distribution<int> jitter(-2, 2), step(0, 16);
  for (int y = 0; y < h; ++y) {
    const int base = 60 + (y * 7) % 120;
    for (int x = 0; x < w; ++x) {
      const int stepUp = (x / 9) % 2 ? step(rng) : 0;
      const int v = base + stepUp + jitter(rng);
      put(im, x, y, std::clamp(v + jitter(rng), 0, 255), std::clamp(v, 0, 255), std::clamp(v - jitter(rng), 0, 255));
    }
  }
  for (int y = h / 4; y < h / 2; ++y)  // a white block with hard edges
    for (int x = w / 3; x < w / 2; ++x) put(im, x, y, 250, 245, 240);
  return im;
}

TEST(ImageFxaa, MatchesTheShadersFormulaOnEveryPixel) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const Image card = testCard(97, 61, seed);
    const PixelRect whole{0, 0, 97, 61};
    const Image expected = oracle(card, whole);
    ASSERT_GT(differing(card, expected), 200) << "the card must have edges the filter softens";
    EXPECT_EQ(differing(filtered(card, whole, 1), expected), 0) << "seed " << seed;
  }
}

// Colours of every hue whose neighbourhoods span a few levels either side
// of the flat threshold (0.04 of luma), with alpha below 1 (masked parts
// draw it; the pass writes 1 over its rectangle). A flat search that skips
// one pixel the shader changes fails here.
Image nearThreshold(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> colour(20, 235), offset(-9, 9), alpha(150, 255);
  Image im = blank(w, h);
  for (int by = 0; by < h; by += 4)
    for (int bx = 0; bx < w; bx += 4) {
      const int r = colour(rng), g = colour(rng), b = colour(rng);
      for (int y = by; y < std::min(by + 4, h); ++y)
        for (int x = bx; x < std::min(bx + 4, w); ++x)
          put(im, x, y, r + offset(rng), g + offset(rng), b + offset(rng), alpha(rng));
    }
  return im;
}

TEST(ImageFxaa, MatchesTheShaderNearTheFlatThresholdAndWritesOpaqueAlpha) {
  for (unsigned seed : {11u, 12u, 13u, 14u}) {
    const Image card = nearThreshold(256, 256, seed);
    const PixelRect r{3, 2, 250, 253};
    const Image expected = oracle(card, r);
    EXPECT_EQ(differing(filtered(card, r, 2), expected), 0) << "seed " << seed;
  }
}

TEST(ImageFxaa, SplitsGiveTheSameImage) {
  const Image card = testCard(80, 50, 7);
  const PixelRect r{5, 3, 71, 47};
  const Image one = filtered(card, r, 1);
  EXPECT_EQ(differing(filtered(card, r, 2), one), 0);
  EXPECT_EQ(differing(filtered(card, r, 3), one), 0);
  EXPECT_EQ(differing(one, oracle(card, r)), 0);
}

TEST(ImageFxaa, LeavesFlatAreasAndEverythingOutsideTheRectangleAlone) {
  Image im = blank(40, 30);
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 40; ++x) put(im, x, y, 100 + x, 90 + y, 80);  // a smooth ramp: flat to the filter
  EXPECT_EQ(differing(filtered(im, {0, 0, 40, 30}, 2), im), 0);
  for (int y = 0; y < 30; ++y)
    for (int x = 20; x < 40; ++x) put(im, x, y, 255, 255, 255);  // a hard vertical edge at x = 20
  const Image out = filtered(im, {10, 0, 30, 15}, 2);
  int softened = 0;
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 40; ++x) {
      const std::size_t i = (std::size_t(y) * 40 + std::size_t(x)) * 4;
      const bool changed = out.rgba[i] != im.rgba[i] || out.rgba[i + 1] != im.rgba[i + 1];
      if (y >= 15 || x < 10 || x >= 30) {
        EXPECT_FALSE(changed) << x << "," << y;
      }
      softened += changed;
    }
  EXPECT_EQ(softened, 2 * 15);  // both sides of the edge, on the rectangle's 15 rows
}

// A rectangle from a projection can reach past the image, or be empty.
TEST(ImageFxaa, ClampsTheRectangleToTheImage) {
  const Image card = testCard(33, 21, 4);
  const Image whole = filtered(card, {0, 0, 33, 21}, 2);
  EXPECT_EQ(differing(filtered(card, {-50, -7, 1000, 99}, 2), whole), 0);
  EXPECT_EQ(differing(filtered(card, {12, 5, 12, 20}, 2), card), 0);
  EXPECT_EQ(differing(filtered(card, {40, 30, 60, 50}, 2), card), 0);
  EXPECT_EQ(differing(filtered(card, {20, 15, 3, 2}, 2), card), 0);  // inverted
  const Image one = blank(1, 1);
  EXPECT_EQ(differing(filtered(one, {0, 0, 1, 1}, 2), one), 0);
}

}  // namespace
}  // namespace facsrig
