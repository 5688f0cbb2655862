#include "render/facing_cull.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <optional>

#include "render/camera.hpp"

namespace facsrig::render {

void projectForCulling(const glm::vec3* positions, std::size_t count, const glm::mat4& clipFromModel,
                       glm::vec2 halfViewport, glm::vec2* window) {
  const glm::mat4& m = clipFromModel;
  // Plain floats in and out, and the NaN chosen with bit masks, not a
  // branch or a select: so the loop vectorises (a third of the time).
  const float* __restrict in = &positions[0].x;
  float* __restrict out = &window[0].x;
  for (std::size_t i = 0; i < count; ++i) {
    const float px = in[3 * i], py = in[3 * i + 1], pz = in[3 * i + 2];
    const float x = m[0][0] * px + m[1][0] * py + m[2][0] * pz + m[3][0];
    const float y = m[0][1] * px + m[1][1] * py + m[2][1] * pz + m[3][1];
    const float z = m[0][2] * px + m[1][2] * py + m[2][2] * pz + m[3][2];
    const float w = m[0][3] * px + m[1][3] * py + m[2][3] * pz + m[3][3];
    // Inside the view by a little: llvmpipe clips at the planes themselves
    // (no guard band), and the pieces of a clipped triangle are judged one
    // by one, so a triangle with a corner near or past a plane is the GPU's.
    const float reach = w * (1.0f - 1.0f / 1024.0f);
    const std::uint32_t inside = std::uint32_t(w > 1e-6f) & std::uint32_t(std::abs(x) <= reach) &
                                 std::uint32_t(std::abs(y) <= reach) & std::uint32_t(std::abs(z) <= reach);
    const float inv = 1.0f / w;
    const std::uint32_t keep = 0u - inside, nan = 0x7fc00000u;
    out[2 * i] = std::bit_cast<float>((std::bit_cast<std::uint32_t>(x * inv * halfViewport.x) & keep) | (nan & ~keep));
    out[2 * i + 1] = std::bit_cast<float>((std::bit_cast<std::uint32_t>(y * inv * halfViewport.y) & keep) | (nan & ~keep));
  }
}

float projectionErrorPixels(const glm::mat4& p, glm::vec2 halfViewport, float reach, float nearestDepth) {
  const float scale = std::max(halfViewport.x * std::abs(p[0][0]), halfViewport.y * std::abs(p[1][1]));
  float pixelsPerUnit = scale;  // orthographic: the same at every depth
  if (const std::optional<float> nearPlane = perspectiveNearPlane(p)) {
    pixelsPerUnit = scale / std::max(nearestDepth, *nearPlane);
  } else if (p[3][3] != 1.0f || p[2][3] != 0.0f) {
    return INFINITY;  // neither orthographic nor a perspective with its near plane in front
  }
  // Eight units in the last place (2^-24 each): three roundings on either
  // side, with room to spare.
  const float error = std::ldexp(reach * pixelsPerUnit, -21);
  return std::isfinite(error) ? error : INFINITY;
}

PixelCentres pixelCentresOf(glm::vec2 halfViewport) {
  // A window position is pixels from the viewport's centre; centres sit
  // half a pixel past whole pixels from its corner.
  return {halfViewport - 0.5f};
}

namespace {

// Twice a triangle's area may be off by this per pixel of its edges' |dx| +
// |dy| before it is taken for a back face (the header says why).
constexpr float kEdgeMargin = 1.0f / 64.0f;

// A pixel centre this near a triangle's box counts as in it (snapping moves
// corners by 1/512 pixel, our projection's error is kept below 1/256).
constexpr float kCentreMargin = 1.0f / 64.0f;

// Whether [lo, hi], each end widened by the margin, holds no whole number.
inline bool holdsNoWholeNumber(float lo, float hi) {
  return std::floor(hi + kCentreMargin) < std::ceil(lo - kCentreMargin);
}

template <bool kCentres>
std::size_t keep(const glm::vec2* window, const std::uint32_t* indices, std::size_t count, float sign, glm::vec2 shift,
                 std::uint32_t* out) {
  std::size_t n = 0;
  std::size_t t = 0;
  for (; t + 3 <= count; t += 3) {
    const std::uint32_t i0 = indices[t], i1 = indices[t + 1], i2 = indices[t + 2];
    const glm::vec2 a = window[i0], e1 = window[i1] - a, e2 = window[i2] - a;
    // Twice the area, positive for a front face; a NaN corner keeps it.
    const float area2 = sign * (e1.x * e2.y - e1.y * e2.x);
    const glm::vec2 e3 = e2 - e1;
    const float edges = std::abs(e1.x) + std::abs(e1.y) + std::abs(e2.x) + std::abs(e2.y) + std::abs(e3.x) + std::abs(e3.y);
    bool drop = area2 < -(edges * kEdgeMargin + 1.0f / 1024.0f);
    if constexpr (kCentres) {
      // A NaN corner (the area is NaN then) keeps the triangle: min and
      // max would pass over it.
      const glm::vec2 b = window[i1], c = window[i2];
      const glm::vec2 lo = glm::min(glm::min(a, b), c) + shift, hi = glm::max(glm::max(a, b), c) + shift;
      // A box over a pixel (and the margins) wide and tall holds a centre:
      // only narrower ones need the floors, which do not vectorise.
      const glm::vec2 size = hi - lo;
      if (!drop && std::min(size.x, size.y) < 1.0f + 2.0f * kCentreMargin && area2 == area2)
        drop = holdsNoWholeNumber(lo.x, hi.x) || holdsNoWholeNumber(lo.y, hi.y);
    }
    // Written always, kept by advancing: no branch to mispredict.
    out[n] = i0, out[n + 1] = i1, out[n + 2] = i2;
    n += drop ? 0 : 3;
  }
  for (; t < count; ++t) out[n++] = indices[t];
  return n;
}

}  // namespace

std::size_t keepFacing(const glm::vec2* window, const std::uint32_t* indices, std::size_t count, bool clockwiseFront,
                       const PixelCentres* centres, std::uint32_t* out) {
  const float sign = clockwiseFront ? -1.0f : 1.0f;
  return centres ? keep<true>(window, indices, count, sign, centres->shift, out)
                 : keep<false>(window, indices, count, sign, glm::vec2(0.0f), out);
}

}  // namespace facsrig::render
