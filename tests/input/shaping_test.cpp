#include <gtest/gtest.h>

#include "input/shaping.hpp"

using namespace facsrig;
using namespace facsrig::input;

TEST(Shaping, DeadZoneRescalesSoThereIsNoStep) {
  Shaping s;
  s.deadzone = 0.2;
  EXPECT_EQ(shapeValue(s, 0.1, false), 0.0);
  EXPECT_EQ(shapeValue(s, 0.2, false), 0.0);
  EXPECT_NEAR(shapeValue(s, 0.6, false), 0.5, 1e-12);
  EXPECT_NEAR(shapeValue(s, 1.0, false), 1.0, 1e-12);
}

TEST(Shaping, SplitHalvesTakeOneDirectionEach) {
  Shaping neg, pos;
  neg.half = Half::Negative;
  pos.half = Half::Positive;
  EXPECT_NEAR(shapeValue(neg, -0.75, true), 0.75, 1e-12);
  EXPECT_EQ(shapeValue(pos, -0.75, true), 0.0);
  EXPECT_EQ(shapeValue(neg, 0.5, true), 0.0);
  EXPECT_NEAR(shapeValue(pos, 0.5, true), 0.5, 1e-12);
  Shaping full;  // a whole centred axis spans 0..1
  EXPECT_NEAR(shapeValue(full, 0.0, true), 0.5, 1e-12);
  EXPECT_NEAR(shapeValue(full, -1.0, true), 0.0, 1e-12);
}

TEST(Shaping, InvertRangeAndCurves) {
  Shaping s;
  s.invert = true;
  EXPECT_NEAR(shapeValue(s, 0.25, false), 0.75, 1e-12);
  s.half = Half::Positive;
  EXPECT_NEAR(shapeValue(s, -0.4, true), 0.4, 1e-12);

  Shaping r;
  r.rangeLo = 0.1;
  r.rangeHi = 0.9;
  EXPECT_EQ(shapeValue(r, 0.05, false), 0.0);
  EXPECT_NEAR(shapeValue(r, 0.5, false), 0.5, 1e-12);
  EXPECT_EQ(shapeValue(r, 0.95, false), 1.0);

  Shaping g;
  g.curve.gamma = 2.0;
  EXPECT_NEAR(shapeValue(g, 0.5, false), 0.25, 1e-12);
  Shaping p;
  p.curve.points = {{0, 0}, {0.5, 0.1}, {1, 1}};
  EXPECT_NEAR(shapeValue(p, 0.25, false), 0.05, 1e-12);
  EXPECT_NEAR(shapeValue(p, 0.75, false), 0.55, 1e-12);
}

TEST(Shaping, NonFiniteInputIsRest) {
  Shaping s;
  EXPECT_EQ(shapeValue(s, std::numeric_limits<double>::quiet_NaN(), false), 0.0);
}

TEST(Shaping, HoldKeepsThePeakUntilTheControlLeavesRestAgain) {
  Shaping s;
  s.hold = true;
  ShapingState st;
  EXPECT_NEAR(shapeTick(s, st, 0.3, 60), 0.3, 1e-12);
  EXPECT_NEAR(shapeTick(s, st, 0.8, 60), 0.8, 1e-12);
  EXPECT_NEAR(shapeTick(s, st, 0.4, 60), 0.8, 1e-12);  // on its way back: held
  EXPECT_NEAR(shapeTick(s, st, 0.0, 60), 0.8, 1e-12);  // at rest: still held
  EXPECT_NEAR(shapeTick(s, st, 0.2, 60), 0.2, 1e-12);  // pushed again: a new level
}

TEST(Shaping, SmoothingApproachesAndSettlesExactly) {
  Shaping s;
  s.smoothing = 0.05;  // 50 ms
  ShapingState st;
  const double first = shapeTick(s, st, 1.0, 60);
  EXPECT_GT(first, 0.0);
  EXPECT_LT(first, 1.0);
  double v = first;
  for (int i = 0; i < 120; ++i) v = shapeTick(s, st, 1.0, 60);
  EXPECT_EQ(v, 1.0);
}
