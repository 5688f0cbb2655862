#include "image/fxaa.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace facsrig::image {
namespace {

// Rows [begin, end) of `rows` for part `part` of `parts`.
std::pair<int, int> share(int rows, int part, int parts) {
  return {int(long(rows) * part / parts), int(long(rows) * (part + 1) / parts)};
}

// A byte's worth of luma, (77 r + 150 g + 29 b) / 256, finds the flat
// pixels: bytes, so the search runs 16 pixels an instruction even on plain
// SSE2. Over all 2^24 colours it lies within -1.45 and +0.45 of the shader's
// luma x 255, so a neighbourhood spanning at most 6 of it spans at most 7.9
// levels (0.031) of the shader's, under its 0.04: smoothstep gives 0 there.
// The others are checked exactly.
inline std::uint8_t quickLuma(const std::uint8_t* p) { return std::uint8_t((77 * p[0] + 150 * p[1] + 29 * p[2]) >> 8); }
constexpr int kFlatSpan = 6;

// As the shader reads an RGBA8 texel, and its luma.
constexpr float kUnit = 1.0f / 255.0f;

struct Rgb {
  float r, g, b;
};
inline Rgb texel(const std::uint8_t* p) { return {p[0] * kUnit, p[1] * kUnit, p[2] * kUnit}; }
inline float luma(Rgb c) { return c.r * 0.299f + c.g * 0.587f + c.b * 0.114f; }
inline Rgb mix(Rgb x, Rgb y, float a) { return {x.r + a * (y.r - x.r), x.g + a * (y.g - x.g), x.b + a * (y.b - x.b)}; }
inline std::uint8_t toUnorm8(float v) { return std::uint8_t(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); }

}  // namespace

void Fxaa::begin(Image& image, PixelRect rect) {
  image_ = &image;
  rect_ = {std::clamp(rect.x0, 0, image.width), std::clamp(rect.y0, 0, image.height), 0, 0};
  rect_.x1 = std::clamp(rect.x1, rect_.x0, image.width);
  rect_.y1 = std::clamp(rect.y1, rect_.y0, image.height);
  source_ = {std::max(rect_.x0 - 1, 0), std::max(rect_.y0 - 1, 0), std::min(rect_.x1 + 1, image.width),
             std::min(rect_.y1 + 1, image.height)};
  if (rect_.x0 == rect_.x1 || rect_.y0 == rect_.y1) source_ = {};
  const std::size_t pixels = std::size_t(source_.x1 - source_.x0) * std::size_t(source_.y1 - source_.y0);
  rgba_.resize(pixels * 4);
  luma_.resize(pixels);
}

void Fxaa::snapshot(int part, int parts) {
  const int w = source_.x1 - source_.x0;
  const auto [r0, r1] = share(source_.y1 - source_.y0, part, parts);
  for (int r = r0; r < r1; ++r) {
    const std::uint8_t* from = image_->rgba.data() + (std::size_t(source_.y0 + r) * image_->width + source_.x0) * 4;
    std::uint8_t* to = rgba_.data() + std::size_t(r) * w * 4;
    std::memcpy(to, from, std::size_t(w) * 4);
    std::uint8_t* l = luma_.data() + std::size_t(r) * w;
    for (int x = 0; x < w; ++x) l[x] = quickLuma(to + 4 * x);
  }
}

void Fxaa::filter(int part, int parts) {
  const int w = source_.x1 - source_.x0, h = source_.y1 - source_.y0;
  const int x0 = rect_.x0 - source_.x0, x1 = rect_.x1 - source_.x0;
  std::vector<std::uint8_t> edge(std::size_t(std::max(w, 0)));
  const auto [r0, r1] = share(rect_.y1 - rect_.y0, part, parts);
  for (int y = rect_.y0 + r0; y < rect_.y0 + r1; ++y) {
    // Source rows of this row and its neighbours, clamped at the image's edge
    // as texelFetch clamps them. The row above (up) is the shader's north:
    // GL counts rows upwards.
    const int sy = y - source_.y0, up = std::max(sy - 1, 0), down = std::min(sy + 1, h - 1);
    const std::uint8_t* lc = luma_.data() + std::size_t(sy) * w;
    const std::uint8_t* lu = luma_.data() + std::size_t(up) * w;
    const std::uint8_t* ld = luma_.data() + std::size_t(down) * w;
    // Most pixels are flat and stay as they are: find the others in a loop
    // the compiler vectorises (the rectangle's first and last columns,
    // whose neighbour may be clamped, are checked with the rest below).
    for (int x = std::max(x0, 1); x < std::min(x1, w - 1); ++x) {
      const std::uint8_t hi = std::max(std::max(std::max(lc[x], lu[x]), std::max(ld[x], lc[x - 1])), lc[x + 1]);
      const std::uint8_t lo = std::min(std::min(std::min(lc[x], lu[x]), std::min(ld[x], lc[x - 1])), lc[x + 1]);
      edge[std::size_t(x)] = std::uint8_t(hi - lo) > kFlatSpan;
    }
    if (x0 < x1) edge[std::size_t(x0)] = edge[std::size_t(x1 - 1)] = 1;
    const std::uint8_t* pc = rgba_.data() + std::size_t(sy) * w * 4;
    const std::uint8_t* pu = rgba_.data() + std::size_t(up) * w * 4;
    const std::uint8_t* pd = rgba_.data() + std::size_t(down) * w * 4;
    std::uint8_t* out = image_->rgba.data() + (std::size_t(y) * image_->width + source_.x0) * 4;
    // The pass writes alpha 1 over its whole rectangle, filtered or not.
    for (int sx = x0; sx < x1; ++sx) out[std::size_t(sx) * 4 + 3] = 255;
    for (int sx = x0; sx < x1; ++sx) {
      std::uint64_t eight = 0;  // skip flat runs eight pixels at a time
      while (sx + 8 <= x1 && (std::memcpy(&eight, &edge[std::size_t(sx)], 8), eight == 0)) sx += 8;
      if (sx >= x1) break;
      if (!edge[std::size_t(sx)]) continue;
      const int left = std::max(sx - 1, 0), right = std::min(sx + 1, w - 1);
      const Rgb c = texel(pc + 4 * sx), n = texel(pu + 4 * sx), s = texel(pd + 4 * sx), e = texel(pc + 4 * right),
                wv = texel(pc + 4 * left);
      const float l = luma(c), ln = luma(n), ls = luma(s), le = luma(e), lw = luma(wv);
      const float lo = std::min(l, std::min(std::min(ln, ls), std::min(le, lw)));
      const float range = std::max(l, std::max(std::max(ln, ls), std::max(le, lw))) - lo;
      if (range <= 0.04f) continue;  // smoothstep gives 0: the pixel stays as it is
      const float vertical = std::fabs(ln + ls - 2.0f * l), horizontal = std::fabs(le + lw - 2.0f * l);
      const Rgb across = vertical >= horizontal ? Rgb{(n.r + s.r) * 0.5f, (n.g + s.g) * 0.5f, (n.b + s.b) * 0.5f}
                                                : Rgb{(e.r + wv.r) * 0.5f, (e.g + wv.g) * 0.5f, (e.b + wv.b) * 0.5f};
      const float t = std::clamp((range - 0.04f) / (0.25f - 0.04f), 0.0f, 1.0f);
      const float amount = t * t * (3.0f - 2.0f * t) * 0.6f;
      const Rgb soft = mix(c, across, amount);
      const Rgb ring{(n.r + s.r + e.r + wv.r) * 0.25f, (n.g + s.g + e.g + wv.g) * 0.25f, (n.b + s.b + e.b + wv.b) * 0.25f};
      const Rgb f = mix(soft, ring, amount * 0.25f);
      std::uint8_t* o = out + std::size_t(sx) * 4;
      o[0] = toUnorm8(f.r), o[1] = toUnorm8(f.g), o[2] = toUnorm8(f.b);
    }
  }
}

}  // namespace facsrig::image
