// Per-vertex wrinkle amounts (render/wrinkle_amounts): zero weights give zero,
// a left target wrinkles only the left, gains add and the amount stays in [0, 1].
#include <gtest/gtest.h>

#include "render/wrinkle_amounts.hpp"

namespace facsrig::test {
namespace {

// Six vertices: 0-1 on the left, 2-3 on the right, 4 on the midline, 5 unmasked.
// Targets: 0 browDown_L, 1 browDown_R, 2 mouthSmile_L.
model::WrinkleMap twoSides() {
  model::WrinkleMap m;
  m.texture = 0;
  m.regions.push_back({"glabella_L", {{0, 1.0f}}, {0, 1, 4}, {1.0f, 0.5f, 0.5f}});
  m.regions.push_back({"glabella_R", {{1, 1.0f}}, {2, 3, 4}, {1.0f, 0.5f, 0.5f}});
  m.regions.push_back({"nasolabial_L", {{2, 1.0f}, {0, 0.5f}}, {1}, {1.0f}});
  return m;
}

TEST(WrinkleAmounts, ZeroWeightsGiveZeroAndInactive) {
  const model::WrinkleMap map = twoSides();
  render::WrinkleAmounts a(map, 6);
  EXPECT_FALSE(a.update({0.0f, 0.0f, 0.0f}));  // nothing changed from the start
  EXPECT_FALSE(a.active());
  for (float x : a.amounts()) EXPECT_EQ(x, 0.0f);
  EXPECT_TRUE(a.update({0.8f, 0.0f, 0.0f}));
  EXPECT_TRUE(a.active());
  EXPECT_TRUE(a.update({0.0f, 0.0f, 0.0f}));  // back to rest: changed, all zero again
  EXPECT_FALSE(a.active());
  for (float x : a.amounts()) EXPECT_EQ(x, 0.0f);
  EXPECT_FALSE(a.update({}));  // missing weights count as zero
}

TEST(WrinkleAmounts, LeftTargetWrinklesTheLeftOnly) {
  const model::WrinkleMap map = twoSides();
  render::WrinkleAmounts a(map, 6);
  ASSERT_TRUE(a.update({0.8f}));
  const std::vector<float>& x = a.amounts();
  EXPECT_FLOAT_EQ(x[0], 0.8f);
  EXPECT_FLOAT_EQ(x[1], 0.4f + 0.4f);  // glabella_L 0.5 x 0.8, nasolabial_L 1 x (0.5 x 0.8)
  EXPECT_EQ(x[2], 0.0f);
  EXPECT_EQ(x[3], 0.0f);
  EXPECT_FLOAT_EQ(x[4], 0.4f);  // the midline: half of each side
  EXPECT_EQ(x[5], 0.0f);
  EXPECT_EQ(a.firstMasked(), 0u);
  EXPECT_EQ(a.endMasked(), 5u);
}

TEST(WrinkleAmounts, DrivesAndAmountsAreClamped) {
  const model::WrinkleMap map = twoSides();
  render::WrinkleAmounts a(map, 6);
  ASSERT_TRUE(a.update({3.0f, 1.0f, 5.0f}));
  const std::vector<float>& x = a.amounts();
  EXPECT_FLOAT_EQ(x[0], 1.0f);  // a drive of 3 counts as 1
  EXPECT_FLOAT_EQ(x[1], 1.0f);  // 0.5 + 1 clamped
  EXPECT_FLOAT_EQ(x[4], 1.0f);  // 0.5 + 0.5
  ASSERT_TRUE(a.update({-2.0f, 0.0f, 0.0f}));  // negative weights do not unwrinkle
  EXPECT_FALSE(a.active());
  for (float v : a.amounts()) EXPECT_EQ(v, 0.0f);
}

// Triangles over vertices 0-5 of twoSides() plus 6-8, which no mask covers.
TEST(WrinkleAmounts, PlainTrianglesComeFirstInTheirOrder) {
  const model::WrinkleMap map = twoSides();
  std::vector<std::uint32_t> tris = {6, 7, 8,  5, 0, 6,  8, 7, 5,  1, 2, 3,  6, 5, 8};
  EXPECT_EQ(render::plainTrianglesFirst(map, tris), 9u);
  EXPECT_EQ(tris, (std::vector<std::uint32_t>{6, 7, 8, 8, 7, 5, 6, 5, 8, 5, 0, 6, 1, 2, 3}));
  std::vector<std::uint32_t> none = {5, 6, 7};
  EXPECT_EQ(render::plainTrianglesFirst(map, none), 3u);  // nothing masked: all plain
  std::vector<std::uint32_t> ragged = {4, 5, 6, 7, 8, 9, 7};
  EXPECT_EQ(render::plainTrianglesFirst(map, ragged), 3u);
  EXPECT_EQ(ragged, (std::vector<std::uint32_t>{7, 8, 9, 4, 5, 6, 7}));  // the stray index stays last
}

}  // namespace
}  // namespace facsrig::test
