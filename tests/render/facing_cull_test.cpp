// render/facing_cull: which triangles may be dropped before llvmpipe sees
// them. Only surely back-facing ones; anything near edge-on, clipped or
// behind the camera stays.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "render/facing_cull.hpp"

namespace facsrig::test {
namespace {

using render::keepFacing;
using render::projectForCulling;

// A camera at z = 2 looking down -z, 90 degree field, square.
glm::mat4 clip() {
  return glm::perspective(glm::radians(90.0f), 1.0f, 0.1f, 10.0f) *
         glm::lookAt(glm::vec3(0, 0, 2), glm::vec3(0), glm::vec3(0, 1, 0));
}

TEST(FacingCull, ProjectsToPixelsFromTheCentreAndMarksWhatCannotBeJudged) {
  const std::vector<glm::vec3> p{{0, 0, 0},     {1, 0.5f, 0},  {0, 0, 3},        // centre; right and up; behind the camera
                                 {2.2f, 0, 0},  {0, 0, -9.5f},  {1.999f, 0, 0},    // past the side; past the far plane; at the side
                                 {1.99f, 0, 0}};                                   // just inside it
  std::vector<glm::vec2> w(p.size());
  projectForCulling(p.data(), p.size(), clip(), glm::vec2(100.0f, 50.0f), w.data());
  EXPECT_FLOAT_EQ(w[0].x, 0.0f);
  EXPECT_FLOAT_EQ(w[0].y, 0.0f);
  EXPECT_NEAR(w[1].x, 50.0f, 1e-3f);  // x / distance = 0.5 of the half width
  EXPECT_NEAR(w[1].y, 12.5f, 1e-3f);
  EXPECT_TRUE(std::isnan(w[2].x) && std::isnan(w[2].y));
  EXPECT_TRUE(std::isnan(w[3].x));
  EXPECT_TRUE(std::isnan(w[4].x));
  EXPECT_TRUE(std::isnan(w[5].x)) << "llvmpipe clips at the planes: a corner on one is the GPU's";
  EXPECT_NEAR(w[6].x, 99.5f, 1e-3f);
}

// Whatever keepFacing drops stays a back face however llvmpipe snaps its
// corners (to 1/256 pixel, here each moved up to 1/512 pixel either way):
// random triangles of every size from slivers to hundreds of pixels.
TEST(FacingCull, NothingDroppedTurnsToTheFrontWhenCornersAreSnapped) {
  std::uint32_t state = 12345u;
  const auto next = [&] {
    state = state * 1664525u + 1013904223u;
    return float(state >> 8) / float(1 << 24);  // [0, 1)
  };
  int dropped = 0, nearEdge = 0;
  for (int trial = 0; trial < 200000; ++trial) {
    const float size = std::pow(10.0f, next() * 3.0f - 1.0f);  // 0.1 to 100 pixels
    const glm::vec2 a(next() * 1000.0f - 500.0f, next() * 1000.0f - 500.0f);
    std::vector<glm::vec2> w{a, a + size * glm::vec2(next() - 0.5f, next() - 0.5f),
                             a + size * glm::vec2(next() - 0.5f, next() - 0.5f)};
    if (trial % 2) w[2] = w[0] + (w[1] - w[0]) * next() + glm::vec2(next() - 0.5f, next() - 0.5f) * 0.01f;  // a sliver
    const std::uint32_t idx[3] = {0, 1, 2};
    std::uint32_t out[3];
    if (keepFacing(w.data(), idx, 3, false, nullptr, out) == 3) continue;
    ++dropped;
    for (int k = 0; k < 8; ++k) {
      std::int64_t f[3][2];
      for (int v = 0; v < 3; ++v)
        for (int c = 0; c < 2; ++c) f[v][c] = std::llround((w[std::size_t(v)][c] + (next() - 0.5f) / 256.0f) * 256.0f);
      const std::int64_t area2 = (f[1][0] - f[0][0]) * (f[2][1] - f[0][1]) - (f[1][1] - f[0][1]) * (f[2][0] - f[0][0]);
      ASSERT_LT(area2, 0) << "trial " << trial;
      nearEdge += area2 > -256 * 4;  // within a few square pixels of turning
    }
  }
  EXPECT_GT(dropped, 30000);
  EXPECT_GT(nearEdge, 0) << "the test should reach triangles close to the margin";
}

TEST(FacingCull, KeepsFrontFacesAndDropsSurelyBackFacesInOrder) {
  // Window positions: a 10-pixel right triangle wound both ways, twice.
  const std::vector<glm::vec2> w{{0, 0}, {10, 0}, {0, 10}};
  const std::vector<std::uint32_t> idx{0, 1, 2, 0, 2, 1, 1, 2, 0, 2, 1, 0};  // ccw, cw, ccw, cw
  std::vector<std::uint32_t> out(idx.size());
  ASSERT_EQ(keepFacing(w.data(), idx.data(), idx.size(), false, nullptr, out.data()), 6u);
  EXPECT_EQ(std::vector<std::uint32_t>(out.begin(), out.begin() + 6), (std::vector<std::uint32_t>{0, 1, 2, 1, 2, 0}));
  // Mirrored: the clockwise ones are the fronts.
  ASSERT_EQ(keepFacing(w.data(), idx.data(), idx.size(), true, nullptr, out.data()), 6u);
  EXPECT_EQ(std::vector<std::uint32_t>(out.begin(), out.begin() + 6), (std::vector<std::uint32_t>{0, 2, 1, 2, 1, 0}));
}

TEST(FacingCull, KeepsWhatSnappingCouldTurnAround) {
  // A back-facing sliver 20 pixels long and 0.01 wide: snapping corners to
  // 1/256 pixel could make it front-facing, so it stays. Half a pixel wide
  // it is surely a back face and goes.
  std::vector<glm::vec2> w{{0, 0}, {10, 0.01f}, {20, 0}, {0, 0}, {10, 0.5f}, {20, 0}};
  const std::vector<std::uint32_t> idx{0, 1, 2, 3, 4, 5};
  std::vector<std::uint32_t> out(idx.size());
  EXPECT_EQ(keepFacing(w.data(), idx.data(), 3, false, nullptr, out.data()), 3u);
  EXPECT_EQ(keepFacing(w.data(), idx.data() + 3, 3, false, nullptr, out.data()), 0u);
  // A corner that could not be judged keeps its triangle.
  w[4] = glm::vec2(NAN);
  EXPECT_EQ(keepFacing(w.data(), idx.data() + 3, 3, false, nullptr, out.data()), 3u);
}

// With one sample per pixel a front face that holds no pixel centre across
// or down makes no fragment: it goes, and nothing that could hold one.
TEST(FacingCull, DropsFrontFacesBetweenThePixelCentresOnly) {
  const render::PixelCentres even = render::pixelCentresOf(glm::vec2(4.0f)), odd = render::pixelCentresOf(glm::vec2(4.5f));
  // 8x8: centres at window -3.5, -2.5, ..., 3.5; 9x9: at -4, -3, ..., 4.
  const auto kept = [](std::vector<glm::vec2> w, const render::PixelCentres* c) {
    const std::uint32_t idx[3] = {0, 1, 2};
    std::uint32_t out[3];
    return keepFacing(w.data(), idx, 3, false, c, out) == 3;
  };
  const auto tri = [](float x0, float y0, float x1, float y1) {  // a front face spanning [x0, x1] x [y0, y1]
    return std::vector<glm::vec2>{{x0, y0}, {x1, y0}, {x0, y1}};
  };
  EXPECT_FALSE(kept(tri(0.6f, 0.6f, 1.4f, 1.4f), &even)) << "between the centres at 0.5 and 1.5";
  EXPECT_TRUE(kept(tri(0.3f, 0.3f, 0.7f, 0.7f), &even)) << "around the centre at (0.5, 0.5)";
  EXPECT_FALSE(kept(tri(0.3f, 0.3f, 0.7f, 0.7f), &odd)) << "between the centres at 0 and 1";
  EXPECT_TRUE(kept(tri(0.6f, 0.6f, 1.4f, 1.4f), &odd));
  EXPECT_FALSE(kept(tri(-3.0f, 0.6f, 3.0f, 1.4f), &even)) << "across centres, down between two rows";
  EXPECT_FALSE(kept(tri(0.6f, -3.0f, 1.4f, 3.0f), &even)) << "down centres, across between two columns";
  EXPECT_TRUE(kept(tri(0.6f, 0.6f, 1.4f, 1.4f), nullptr)) << "without centres only back faces go";
  // The margin: a box ending 1/128 pixel short of a centre stays (snapping
  // could reach it), 1/16 short goes.
  EXPECT_TRUE(kept(tri(0.6f, 0.6f, 1.5f - 1.0f / 128.0f, 1.5f - 1.0f / 128.0f), &even));
  EXPECT_FALSE(kept(tri(0.6f, 0.6f, 1.5f - 1.0f / 16.0f, 1.5f - 1.0f / 16.0f), &even));
  EXPECT_TRUE(kept(tri(0.5f + 1.0f / 128.0f, 0.5f + 1.0f / 128.0f, 1.4f, 1.4f), &even));
  // A corner that could not be judged keeps the triangle.
  std::vector<glm::vec2> w = tri(0.6f, 0.6f, 1.4f, 1.4f);
  w[1] = glm::vec2(NAN);
  EXPECT_TRUE(kept(w, &even));
}

// The bound on how far the culling's projection can stray from llvmpipe's
// grows with the coordinates' size and the pixels per unit; a portrait at
// the origin stays far below what the margins allow, a head far from it in
// a zoomed 4K frame does not.
TEST(FacingCull, ProjectionErrorGrowsWithReachAndPixelsPerUnit) {
  const glm::mat4 p = glm::perspective(glm::radians(22.0f), 1.0f, 0.7f, 2.0f);
  const float portrait = render::projectionErrorPixels(p, glm::vec2(256.0f), 1.2f, 0.85f);
  EXPECT_LT(portrait, render::kTrustedProjectionError / 3.0f);
  EXPECT_FLOAT_EQ(render::projectionErrorPixels(p, glm::vec2(512.0f), 1.2f, 0.85f), 2.0f * portrait);
  EXPECT_FLOAT_EQ(render::projectionErrorPixels(p, glm::vec2(256.0f), 12.0f, 0.85f), 10.0f * portrait);
  EXPECT_FLOAT_EQ(render::projectionErrorPixels(p, glm::vec2(256.0f), 1.2f, 0.1f), portrait * 0.85f / 0.7f)
      << "never nearer than the near plane";
  EXPECT_GT(render::projectionErrorPixels(p, glm::vec2(1920.0f, 1080.0f), 10.0f, 0.25f), render::kTrustedProjectionError);
  const glm::mat4 o = glm::ortho(-1.0f, 1.0f, -1.0f, 1.0f, 0.1f, 10.0f);
  EXPECT_NEAR(render::projectionErrorPixels(o, glm::vec2(256.0f), 2.0f, 1.0f), std::ldexp(2.0f * 256.0f, -21), 1e-9f);
  glm::mat4 odd = p;
  odd[2][3] = -0.5f;
  EXPECT_TRUE(std::isinf(render::projectionErrorPixels(odd, glm::vec2(256.0f), 1.0f, 1.0f)));
}

TEST(FacingCull, KeepsATrailingPartialTriangle) {
  const std::vector<glm::vec2> w{{0, 0}, {0, 10}, {10, 0}};
  const std::vector<std::uint32_t> idx{0, 1, 2, 2, 1};  // a back face, then two stray indices
  std::vector<std::uint32_t> out(idx.size());
  ASSERT_EQ(keepFacing(w.data(), idx.data(), idx.size(), false, nullptr, out.data()), 2u);
  EXPECT_EQ(out[0], 2u);
  EXPECT_EQ(out[1], 1u);
}

}  // namespace
}  // namespace facsrig::test
