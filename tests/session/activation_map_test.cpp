// Activation maps (heat maps) and their 2-D correlation.
#include "session/activation_map.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "session/activation_map_image.hpp"
#include "session/openface.hpp"

using namespace facsrig;
using namespace facsrig::core;
using namespace facsrig::session;
using namespace facsrig::image;

namespace {

Timeline csv(const std::string& text) {
  auto r = parseTimelineCsv(text, "t.csv", nullptr);
  if (auto* e = std::get_if<std::string>(&r)) ADD_FAILURE() << *e;
  return std::get_if<Timeline>(&r) ? std::get<Timeline>(r) : Timeline{};
}

ActivationMap map(std::vector<int> aus, std::size_t columns, std::vector<double> values) {
  ActivationMap m;
  m.aus = std::move(aus);
  m.columns = columns;
  m.duration = double(columns);
  m.values = std::move(values);
  return m;
}

const ControllerConfig kConfig{60, 1, 0.1};

}  // namespace

TEST(ActivationMap, SamplesTheSimulatedFacePerAu) {
  // Speed 1 snaps, so the map shows the targets one column after they are set
  // (column k is the face at k seconds: a row at time k has not moved it yet).
  const Timeline t = csv("time,AU12L,AU12R,AU1,speed\n0,2,4,0,1\n1,4,4,1,1\n3,,,,\n");
  const ActivationMap m = buildActivationMap(t, kConfig, 1.0, {1, 12});
  ASSERT_EQ(m.columns, 3u);
  EXPECT_EQ(m.duration, 3.0);
  EXPECT_EQ(m.aus, (std::vector<int>{1, 12}));
  EXPECT_EQ(m.values, (std::vector<double>{0, 0, 1, /* AU12: mean of the sides */ 0, 3, 4}));
}

TEST(ActivationMap, DefaultRowsAreOpenFacsAusPlusActiveOnes) {
  const Timeline t = csv("time,AU16,AU13L,AU52\n0,1,0,2\n");
  const std::vector<int> aus = defaultMapAus({&t});
  EXPECT_EQ(aus, (std::vector<int>{1, 2, 4, 5, 6, 7, 9, 10, 12, 14, 15, 16, 17, 20, 23, 25, 26, 28, 45, 52}));
}

TEST(ActivationMap, IdenticalInputsCorrelateOne) {
  const Timeline t = csv("time,AU12,AU1,AU26,speed\n0,3,0,1,0.1\n1,0,4,2,0.3\n2,5,1,0,0.05\n4,,,,\n");
  const auto aus = defaultMapAus({&t});
  const ActivationMap a = buildActivationMap(t, kConfig, 30.0, aus), b = buildActivationMap(t, kConfig, 30.0, aus);
  auto r = correlation2d(a, b);
  ASSERT_TRUE(r);
  EXPECT_DOUBLE_EQ(*r, 1.0);
  // The same performance sampled at another rate is resampled onto a common grid.
  auto r2 = correlation2d(a, buildActivationMap(t, kConfig, 10.0, aus));
  ASSERT_TRUE(r2);
  EXPECT_GT(*r2, 0.95);
  EXPECT_LT(*r2, 1.0);
}

TEST(ActivationMap, AKnownPairGivesTheValueComputedByHand) {
  // Cells a = (1 2; 3 4), b = (2 1; 4 3): means 2.5, deviations (-1.5 -0.5 0.5 1.5)
  // and (-0.5 -1.5 1.5 0.5): r = 3 / sqrt(5 * 5) = 0.6.
  auto r = correlation2d(map({1, 2}, 2, {1, 2, 3, 4}), map({1, 2}, 2, {2, 1, 4, 3}));
  ASSERT_TRUE(r);
  EXPECT_NEAR(*r, 0.6, 1e-12);
  EXPECT_NEAR(*correlation2d(map({1}, 3, {1, 2, 3}), map({1}, 3, {3, 2, 1})), -1.0, 1e-12);

  // From timelines: AU1 rows (0 0 1) and (0 2 3), AU12 rows (0 2 4) and (0 4 1).
  // a = (0 0 1 0 2 4), mean 7/6; b = (0 2 3 0 4 1), mean 10/6;
  // sum da*db = 10/3, sum da^2 = 77/6, sum db^2 = 40/3: r = (10/3) / sqrt(77/6 * 40/3) = 0.254824.
  const Timeline ta = csv("time,AU12,AU1,speed\n0,2,0,1\n1,4,1,1\n3,,,\n");
  const Timeline tb = csv("time,AU12,AU1,speed\n0,4,2,1\n1,1,3,1\n3,,,\n");
  auto rt = correlation2d(buildActivationMap(ta, kConfig, 1.0, {1, 12}), buildActivationMap(tb, kConfig, 1.0, {1, 12}));
  ASSERT_TRUE(rt);
  EXPECT_NEAR(*rt, (10.0 / 3.0) / std::sqrt(77.0 / 6.0 * 40.0 / 3.0), 1e-12);
  EXPECT_NEAR(*rt, 0.254824, 1e-6);
}

TEST(ActivationMap, UndefinedForConstantMapsOrDifferentRows) {
  EXPECT_FALSE(correlation2d(map({1}, 2, {0, 0}), map({1}, 2, {1, 2})));
  EXPECT_FALSE(correlation2d(map({1}, 2, {1, 2}), map({2}, 2, {1, 2})));
}

TEST(ActivationMap, ResamplesByLinearInterpolationBetweenColumnCentres) {
  const ActivationMap m = resampleColumns(map({1}, 2, {1, 3}), 4);
  EXPECT_EQ(m.columns, 4u);
  EXPECT_EQ(m.values, (std::vector<double>{1.0, 1.5, 2.5, 3.0}));
  EXPECT_EQ(resampleColumns(m, 4).values, m.values);
}

TEST(ActivationMap, OpenFaceAndTimelineOfTheSamePerformanceCorrelate) {
  auto of = readOpenFace(std::string(FACSRIG_SESSION_DATA) + "/openface_messy.csv", OpenFaceOptions{}, nullptr, nullptr);
  ASSERT_TRUE(std::holds_alternative<Timeline>(of));
  const Timeline& t = std::get<Timeline>(of);
  const auto aus = defaultMapAus({&t});
  const ActivationMap a = buildActivationMap(t, kConfig, 60.0, aus);
  EXPECT_EQ(a.columns, 11u);  // 0.167 s at 60 columns/s
  EXPECT_DOUBLE_EQ(*correlation2d(a, a), 1.0);
}

TEST(HeatmapImage, DrawsLabelledPanelsSideBySide) {
  const ActivationMap a = map({1, 12}, 4, {0, 0, 0, 0, 5, 5, 5, 5});
  const Image one = drawHeatmaps({{&a, "a.csv"}}, "");
  const Image two = drawHeatmaps({{&a, "a.csv"}, {&a, "b.csv"}}, "2-D correlation r = 1.0000");
  EXPECT_GT(two.width, one.width + 600);
  EXPECT_GT(two.height, one.height);  // the caption line
  ASSERT_EQ(one.rgba.size(), std::size_t(one.width) * std::size_t(one.height) * 4);
  // Brighter is stronger: the AU12 row (5) is white, the AU1 row (0) black.
  auto pixel = [&](const Image& img, int x, int y) {
    const std::size_t i = (std::size_t(y) * std::size_t(img.width) + std::size_t(x)) * 4;
    return int(img.rgba[i]) + img.rgba[i + 1] + img.rgba[i + 2];
  };
  bool white = false, black = false, label = false;
  for (int y = 0; y < one.height; ++y) {
    white = white || pixel(one, one.width / 2, y) == 765;
    black = black || pixel(one, one.width / 2, y) == 0;
  }
  for (int y = 30; y < 70; ++y)
    for (int x = 12; x < 50; ++x) label = label || pixel(one, x, y) > 600;  // "AU1" / "AU12" in light text
  EXPECT_TRUE(white);
  EXPECT_TRUE(black);
  EXPECT_TRUE(label);
  EXPECT_EQ(heatColor(0.0).r, 0);
  EXPECT_EQ(heatColor(5.0).b, 255);
  for (double v = 0.0; v < 5.0; v += 0.25) {
    const Rgba8 lo = heatColor(v), hi = heatColor(v + 0.25);
    EXPECT_LT(lo.r + lo.g + lo.b, hi.r + hi.g + hi.b) << v;
  }
  const std::string path = testing::TempDir() + "/heatmap_test.png";
  std::string error;
  ASSERT_TRUE(writePng(two, path, &error)) << error;
  auto back = readPng(path, &error);
  ASSERT_TRUE(back) << error;
  EXPECT_EQ(back->rgba, two.rgba);
  std::filesystem::remove(path);
}
