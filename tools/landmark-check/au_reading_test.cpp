// The direction criteria on synthetic 68-point shapes (no dlib, no rendering).
#include <gtest/gtest.h>

#include "tools/landmark-check/au_reading.hpp"

using namespace facsrig::landmark_check;

namespace {

// A plausible neutral face at 768x768 (iBUG order; subject's right on the image's left).
Shape68 neutral() {
  Shape68 s;
  for (int i = 0; i <= 16; ++i) {
    const float t = float(i - 8) / 8.0f;
    s.p[i] = {384 + 184 * t, 620 - 320 * t * t};
  }
  const float browX[10] = {250, 275, 300, 325, 350, 418, 443, 468, 493, 518};
  for (int i = 0; i < 10; ++i) s.p[17 + i] = {browX[i], 260};
  for (int i = 0; i < 4; ++i) s.p[27 + i] = {384, 290.0f + 30 * i};
  for (int i = 0; i < 5; ++i) s.p[31 + i] = {350.0f + 17 * i, 400};
  const glm::vec2 eye[6] = {{-30, 0}, {-10, -8}, {10, -8}, {30, 0}, {10, 8}, {-10, 8}};
  for (int i = 0; i < 6; ++i) s.p[36 + i] = glm::vec2(300, 310) + eye[i], s.p[42 + i] = glm::vec2(468, 310) + eye[i];
  const glm::vec2 mouth[20] = {{334, 480}, {350, 470}, {367, 465}, {384, 467}, {401, 465}, {418, 470}, {434, 480},
                               {418, 495}, {401, 502}, {384, 504}, {367, 502}, {350, 495}, {345, 481}, {367, 476},
                               {384, 477}, {401, 476}, {423, 481}, {401, 486}, {384, 487}, {367, 486}};
  for (int i = 0; i < 20; ++i) s.p[48 + i] = mouth[i];
  return s;
}

// Moves points by (dx, dy); dy < 0 is up in the image.
Shape68 moved(Shape68 s, std::initializer_list<int> idx, float dx, float dy) {
  for (int i : idx) s.p[std::size_t(i)] += glm::vec2(dx, dy);
  return s;
}

Verdict verdict(int code, const Shape68& x, FaceSide side = FaceSide::Both, const Noise& n = {}) {
  return readAu(code, side, neutral(), x, n).verdict;
}

}  // namespace

TEST(AuReading, InterOcularIsTheEyeCentresDistance) { EXPECT_DOUBLE_EQ(interOcular(neutral()), 168.0); }

TEST(AuReading, InnerBrowRaiserNeedsTheInnerEndsUpMoreThanTheOuter) {
  EXPECT_EQ(verdict(1, moved(moved(neutral(), {21, 22}, 0, -6), {17, 26}, 0, -1)), Verdict::Pass);
  // All of the brow up evenly is not AU1's shape.
  EXPECT_EQ(verdict(1, moved(neutral(), {17, 18, 19, 20, 21, 22, 23, 24, 25, 26}, 0, -6)), Verdict::Fail);
  EXPECT_EQ(verdict(1, moved(neutral(), {21, 22}, 0, 6)), Verdict::Fail);  // down
  EXPECT_EQ(verdict(2, moved(neutral(), {17, 26}, 0, -5)), Verdict::Pass);
  EXPECT_EQ(verdict(2, moved(neutral(), {21, 22}, 0, -5)), Verdict::Fail);
}

TEST(AuReading, BrowLowererNeedsDownAndTogether) {
  Shape68 x = moved(moved(neutral(), {19, 24}, 0, 4), {21}, 3, 2);
  x = moved(x, {22}, -3, 2);
  EXPECT_EQ(verdict(4, x), Verdict::Pass);
  EXPECT_EQ(verdict(4, moved(neutral(), {19, 24}, 0, 4)), Verdict::Fail);  // down but not together
}

TEST(AuReading, LipCornerPullerNeedsUpAndOut) {
  Shape68 x = moved(moved(neutral(), {48}, -6, -5), {54}, 6, -5);
  EXPECT_EQ(verdict(12, x), Verdict::Pass);
  EXPECT_EQ(verdict(12, moved(neutral(), {48, 54}, 0, -5)), Verdict::Fail);  // up, not out
  EXPECT_EQ(verdict(15, moved(neutral(), {48, 54}, 0, 5)), Verdict::Pass);
  EXPECT_EQ(verdict(15, x), Verdict::Fail);
}

TEST(AuReading, JawDropAndLipsPartAreTellApart) {
  Shape68 drop = moved(moved(neutral(), {5, 6, 7, 8, 9, 10, 11}, 0, 30), {55, 56, 57, 58, 59, 65, 66, 67}, 0, 25);
  EXPECT_EQ(verdict(26, drop), Verdict::Pass);
  EXPECT_EQ(verdict(25, drop), Verdict::Fail);  // the chin dropped more than the lips parted
  Shape68 part = moved(neutral(), {55, 56, 57, 58, 59, 65, 66, 67}, 0, 8);
  EXPECT_EQ(verdict(25, part), Verdict::Pass);
  EXPECT_EQ(verdict(26, part), Verdict::Fail);  // no chin drop
}

TEST(AuReading, EyeClosureIsARatioOfTheNeutralOpening) {
  Shape68 shut = moved(moved(neutral(), {37, 38, 43, 44}, 0, 14), {40, 41, 46, 47}, 0, -1);  // 16 px -> 1
  EXPECT_EQ(verdict(45, shut), Verdict::Pass);
  EXPECT_EQ(verdict(41, shut), Verdict::Fail);  // a droop leaves the eye open
  Shape68 half = moved(neutral(), {37, 38, 43, 44}, 0, 4);  // 16 -> 12 px
  EXPECT_EQ(verdict(41, half), Verdict::Pass);
  EXPECT_EQ(verdict(45, half), Verdict::Fail);  // 75 % open is not closed
  EXPECT_EQ(verdict(42, half), Verdict::Fail);  // nor a slit
}

TEST(AuReading, MovementWithinTheNoiseFloorDoesNotCount) {
  const Shape68 x = moved(neutral(), {37, 38, 43, 44}, 0, -3);
  EXPECT_EQ(verdict(5, x), Verdict::Pass);
  EXPECT_EQ(verdict(5, moved(neutral(), {37, 38, 43, 44}, 0, -0.4f)), Verdict::Fail);  // under 0.5 px
  Noise n;
  n.cover(neutral(), moved(neutral(), {37, 38, 43, 44}, 0, 2));
  EXPECT_DOUBLE_EQ(n[Measure::UpperLidRise], 2.0);
  EXPECT_DOUBLE_EQ(threshold(n, Measure::UpperLidRise), 4.0);
  EXPECT_EQ(verdict(5, x, FaceSide::Both, n), Verdict::Fail);  // 3 px < 2 x 2 px noise
  EXPECT_DOUBLE_EQ(threshold(n, Measure::MouthWidth), kMinMovementPx);
}

TEST(AuReading, WhatDlibCannotShowIsUnseenNotPassed) {
  const Shape68 x = moved(neutral(), {48}, 5, 0);  // narrower mouth: AU22's only 2D trace
  EXPECT_EQ(verdict(22, x), Verdict::Unseen);
  EXPECT_EQ(verdict(38, moved(moved(neutral(), {31}, -4, 0), {35}, 4, 0)), Verdict::Unseen);
  EXPECT_EQ(verdict(61, neutral()), Verdict::Unseen);
  EXPECT_FALSE(dlibCanSee(62));
  EXPECT_TRUE(dlibCanSee(12));
  EXPECT_EQ(verdict(99, neutral()), Verdict::Unseen);
}

TEST(AuReading, LateralChannelsReadTheirOwnSide) {
  const Shape68 left = moved(neutral(), {54}, 6, -5);  // subject's left corner: image right
  EXPECT_EQ(verdict(12, left, FaceSide::Left), Verdict::Pass);
  EXPECT_EQ(verdict(12, left, FaceSide::Right), Verdict::Fail);
  const SideMovement m = sideMovement(neutral(), left);
  EXPECT_GT(m.left, m.right);
  EXPECT_DOUBLE_EQ(m.right, 0.0);
}

TEST(AuReading, HeadPositionsReadFromTheWholeShape) {
  Shape68 turned = neutral();
  for (auto& p : turned.p) p.x += 20;
  EXPECT_EQ(verdict(51, turned), Verdict::Pass);
  EXPECT_EQ(verdict(52, turned), Verdict::Fail);
  Shape68 closer = neutral();
  for (auto& p : closer.p) p = glm::vec2(384, 384) + (p - glm::vec2(384, 384)) * 1.1f;
  EXPECT_EQ(verdict(57, closer), Verdict::Pass);
  EXPECT_EQ(verdict(58, closer), Verdict::Fail);
}
