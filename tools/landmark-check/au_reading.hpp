// What a 2D 68-point landmark reader (dlib) should see for each AU at 5:
// the FACS directions of tests/face/test_asset.cpp's vertex table, restated
// in image space (pixels, y down, front camera). Depth (z) cannot be seen
// in one front image, so criteria that need it are left out or marked
// unseen. Pure logic: no dlib, no rendering.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

namespace facsrig::landmark_check {

// 68 points in iBUG 300-W / Multi-PIE order, image pixels (x right, y down).
// Point 0 is on the image's left, i.e. the subject's right.
struct Shape68 {
  std::array<glm::vec2, 68> p{};
  glm::vec2 operator[](int i) const { return p[std::size_t(i)]; }
};

// Which side of the face a lateral AU channel drives (the subject's side).
enum class FaceSide { Both, Left, Right };

// Scalar readings of a shape, each signed so that "up", "wider", "more
// open" is positive. Side-restricted for L/R channels where the pair exists.
enum class Measure {
  InnerBrowRise,  // 21, 22
  OuterBrowRise,  // 17, 26
  MidBrowRise,    // 19, 24
  InnerBrowGap,   // x distance 21-22 (smaller: brows together)
  UpperLidRise,   // 37, 38 | 43, 44
  LowerLidRise,   // 40, 41 | 46, 47
  EyeOpening,     // upper-lower lid distance
  NoseWingRise,   // 31, 35
  UpperLipRise,   // 51
  LateralUpperLipRise,  // 50, 52
  CornerRise,     // 48, 54
  MouthWidth,     // 48-54 (one side: corner to the nose bridge, 27)
  LowerLipRise,   // 57
  LipHeight,      // 51-57: the red parts' height
  LipGap,         // 62-66
  ChinRise,       // 8
  NostrilWidth,   // 31-35
  NoseTipX,       // 30, toward the subject's left (image right) is positive
  NoseTipRise,    // 30
  BridgeX,        // 27, toward the subject's left
  FaceScale,      // inter-ocular distance (eye centres)
  Count
};
constexpr int kMeasureCount = int(Measure::Count);
const char* measureName(Measure m);

double measure(const Shape68& s, Measure m, FaceSide side = FaceSide::Both);
// Distance between the two eye centres (means of 36-41 and 42-47).
double interOcular(const Shape68& s);

// Per-measure noise floor (pixels): the largest change seen between readings
// of the same face (e.g. two renders, a shifted render).
struct Noise {
  std::array<double, kMeasureCount> px{};
  double operator[](Measure m) const { return px[std::size_t(m)]; }
  // Grows each entry to cover the difference between two readings of one face.
  void cover(const Shape68& a, const Shape68& b);
};
// Changes smaller than this are not taken as movement, whatever the noise.
constexpr double kMinMovementPx = 0.5;
// A change counts when it is beyond 2x the noise floor and kMinMovementPx.
double threshold(const Noise& n, Measure m);

enum class Verdict { Pass, Fail, Unseen };
const char* verdictName(Verdict v);

struct AuReading {
  Verdict verdict = Verdict::Unseen;
  std::string expectation;  // FACS, in dlib's terms ("inner brow up more than outer")
  std::string detail;       // the changes read, pixels and /IOD; what failed
  std::string movedMost;    // the measure that changed most, relative to its threshold
};

// The FACS reading of AU `code` (side: which channel) from neutral `r` to `x`,
// with readings of the same identity; iod normalises the figures.
AuReading readAu(int code, FaceSide side, const Shape68& r, const Shape68& x, const Noise& noise);
// Whether the catalog AU is something dlib's 68 points can show at all.
bool dlibCanSee(int code);

// For an L/R channel: mean landmark movement (pixels) on the subject's left
// and right half (split at the neutral nose bridge, point 27).
struct SideMovement {
  double left = 0, right = 0;
};
SideMovement sideMovement(const Shape68& r, const Shape68& x);

}  // namespace facsrig::landmark_check
