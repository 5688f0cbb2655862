#include "tools/landmark-check/au_reading.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>

namespace facsrig::landmark_check {

namespace {

// Subject's right / left member of each pair (dlib's order: right first).
struct Pair {
  std::vector<int> right, left;
};

double rise(const Shape68& s, const std::vector<int>& idx) {
  double y = 0;
  for (int i : idx) y += s[i].y;
  return -y / double(idx.size());  // image y grows down
}

double sided(const Shape68& s, const Pair& p, FaceSide side, double (*f)(const Shape68&, const std::vector<int>&)) {
  if (side == FaceSide::Right) return f(s, p.right);
  if (side == FaceSide::Left) return f(s, p.left);
  std::vector<int> all = p.right;
  all.insert(all.end(), p.left.begin(), p.left.end());
  return f(s, all);
}

double dist(const Shape68& s, int a, int b) { return double(glm::length(s[a] - s[b])); }

double eyeOpening(const Shape68& s, FaceSide side) {
  const double right = (dist(s, 37, 41) + dist(s, 38, 40)) / 2, left = (dist(s, 43, 47) + dist(s, 44, 46)) / 2;
  return side == FaceSide::Right ? right : side == FaceSide::Left ? left : (left + right) / 2;
}

glm::vec2 centre(const Shape68& s, int from) {
  glm::vec2 c(0.0f);
  for (int i = from; i < from + 6; ++i) c += s[i];
  return c / 6.0f;
}

std::string figure(double px, double iod) {
  char b[64];
  std::snprintf(b, sizeof b, "%+.1f px (%+.3f IOD)", px, px / iod);
  return b;
}

// Builds one AU's reading from its checks.
class Checks {
 public:
  Checks(FaceSide side, const Shape68& r, const Shape68& x, const Noise& n)
      : side_(side), r_(r), x_(x), n_(n), iod_(interOcular(r)) {}

  double change(Measure m) const { return measure(x_, m, side_) - measure(r_, m, side_); }
  // The measure moves by more than its threshold in the direction `sign`.
  void moves(Measure m, int sign) {
    const double c = change(m), t = threshold(n_, m);
    note(m, c, t);
    if (!(c * sign > t)) fail(std::string(measureName(m)) + (sign > 0 ? " not up/wider" : " not down/narrower"));
  }
  // a changes more than b (b's change times signB), beyond the noise of both.
  void more(Measure a, Measure b, int signB = +1) {
    const double ca = change(a), cb = signB * change(b);
    note(a, ca, threshold(n_, a));
    note(b, cb, threshold(n_, b));
    if (!(ca - cb > threshold(n_, a) + threshold(n_, b) - kMinMovementPx))
      fail(std::string(measureName(a)) + " not more than " + (signB < 0 ? "the fall of " : "") + measureName(b));
  }
  // a does not move beyond its threshold in direction sign.
  void stays(Measure m, int sign) {
    const double c = change(m), t = threshold(n_, m);
    note(m, c, t);
    if (c * sign > t) fail(std::string(measureName(m)) + " moved");
  }
  // Eye opening at most `ratio` of neutral (lo = false) or above it (lo = true).
  void eyeRatio(double ratio, bool atMost) {
    const double o = eyeOpening(x_, side_), o0 = eyeOpening(r_, side_);
    char b[96];
    std::snprintf(b, sizeof b, "eye opening %.1f of %.1f px (%.0f %%)", o, o0, 100 * o / o0);
    add(b);
    if (atMost ? !(o <= ratio * o0) : !(o > ratio * o0))
      fail(std::string(atMost ? "eye opening not below " : "eye opening not above ") +
           std::to_string(int(ratio * 100)) + " % of neutral");
  }
  AuReading done(std::string expectation, bool visible) const {
    AuReading out;
    out.expectation = std::move(expectation);
    out.detail = detail_ + (fails_.empty() ? "" : "; FAILED: " + fails_);
    out.movedMost = best_ < 0 ? "" : measureName(Measure(best_));
    out.verdict = !visible ? Verdict::Unseen : fails_.empty() ? Verdict::Pass : Verdict::Fail;
    return out;
  }

 private:
  void note(Measure m, double c, double t) {
    if (noted_[std::size_t(m)]) return;
    noted_[std::size_t(m)] = true;
    add(std::string(measureName(m)) + " " + figure(c, iod_));
    if (std::abs(c) / t > bestRatio_) bestRatio_ = std::abs(c) / t, best_ = int(m);
  }
  void add(const std::string& s) { detail_ += (detail_.empty() ? "" : ", ") + s; }
  void fail(const std::string& s) { fails_ += (fails_.empty() ? "" : "; ") + s; }

  FaceSide side_;
  const Shape68 &r_, &x_;
  const Noise& n_;
  double iod_;
  std::string detail_, fails_;
  double bestRatio_ = 0;
  int best_ = -1;
  std::array<bool, kMeasureCount> noted_{};
};

}  // namespace

const char* measureName(Measure m) {
  static const char* names[kMeasureCount] = {
      "inner brow rise", "outer brow rise", "mid brow rise", "inner brow gap", "upper lid rise",
      "lower lid rise",  "eye opening",     "nose wing rise", "upper lip rise", "lateral upper lip rise",
      "corner rise",     "mouth width",     "lower lip rise", "lip height",     "lip gap",
      "chin rise",       "nostril width",   "nose tip x",     "nose tip rise",  "bridge x",
      "face scale"};
  return names[int(m)];
}

double interOcular(const Shape68& s) { return double(glm::length(centre(s, 42) - centre(s, 36))); }

double measure(const Shape68& s, Measure m, FaceSide side) {
  switch (m) {
    case Measure::InnerBrowRise: return sided(s, {{21}, {22}}, side, rise);
    case Measure::OuterBrowRise: return sided(s, {{17}, {26}}, side, rise);
    case Measure::MidBrowRise: return sided(s, {{19}, {24}}, side, rise);
    case Measure::InnerBrowGap: return double(s[22].x - s[21].x);
    case Measure::UpperLidRise: return sided(s, {{37, 38}, {43, 44}}, side, rise);
    case Measure::LowerLidRise: return sided(s, {{40, 41}, {46, 47}}, side, rise);
    case Measure::EyeOpening: return eyeOpening(s, side);
    case Measure::NoseWingRise: return sided(s, {{31}, {35}}, side, rise);
    case Measure::UpperLipRise: return rise(s, {51});
    case Measure::LateralUpperLipRise: return sided(s, {{50}, {52}}, side, rise);
    case Measure::CornerRise: return sided(s, {{48}, {54}}, side, rise);
    case Measure::MouthWidth:
      // One side: corner to the nose bridge (27), which a one-sided pull leaves
      // in place while it drags the lip's midline (51) along.
      if (side == FaceSide::Right) return double(s[27].x - s[48].x);
      if (side == FaceSide::Left) return double(s[54].x - s[27].x);
      return dist(s, 48, 54);
    case Measure::LowerLipRise: return rise(s, {57});
    case Measure::LipHeight: return dist(s, 51, 57);
    case Measure::LipGap: return dist(s, 62, 66);
    case Measure::ChinRise: return rise(s, {8});
    case Measure::NostrilWidth: return dist(s, 31, 35);
    case Measure::NoseTipX: return double(s[30].x);
    case Measure::NoseTipRise: return rise(s, {30});
    case Measure::BridgeX: return double(s[27].x);
    case Measure::FaceScale: return interOcular(s);
    case Measure::Count: break;
  }
  return 0;
}

void Noise::cover(const Shape68& a, const Shape68& b) {
  for (int m = 0; m < kMeasureCount; ++m)
    for (FaceSide side : {FaceSide::Both, FaceSide::Left, FaceSide::Right})
      px[std::size_t(m)] = std::max(px[std::size_t(m)], std::abs(measure(a, Measure(m), side) - measure(b, Measure(m), side)));
}

double threshold(const Noise& n, Measure m) { return std::max(2 * n[m], kMinMovementPx); }

const char* verdictName(Verdict v) { return v == Verdict::Pass ? "pass" : v == Verdict::Fail ? "FAIL" : "unseen"; }

bool dlibCanSee(int code) {
  // 22: lips forward (depth); 38/39: 1-1.5 mm at the nostril wing, below the
  // predictor's resolution; 61/62: no pupil landmarks.
  return code != 22 && code != 38 && code != 39 && code != 61 && code != 62;
}

AuReading readAu(int code, FaceSide side, const Shape68& r, const Shape68& x, const Noise& noise) {
  using M = Measure;
  Checks c(side, r, x, noise);
  std::string e;
  switch (code) {
    case 1: e = "inner brow up, more than outer"; c.moves(M::InnerBrowRise, +1); c.more(M::InnerBrowRise, M::OuterBrowRise); break;
    case 2: e = "outer brow up, more than inner"; c.moves(M::OuterBrowRise, +1); c.more(M::OuterBrowRise, M::InnerBrowRise); break;
    case 4: e = "brows down and together"; c.moves(M::MidBrowRise, -1); c.moves(M::InnerBrowGap, -1); break;
    case 5: e = "upper lid up"; c.moves(M::UpperLidRise, +1); break;
    case 6: e = "lower lid up, eye narrowed"; c.moves(M::LowerLidRise, +1); c.moves(M::EyeOpening, -1); break;
    case 7: e = "lower lid up, eye narrowed"; c.moves(M::LowerLidRise, +1); c.moves(M::EyeOpening, -1); break;
    case 9: e = "nose wings up"; c.moves(M::NoseWingRise, +1); break;
    case 10: e = "upper lip up (middle and sides)"; c.moves(M::UpperLipRise, +1); c.moves(M::LateralUpperLipRise, +1); break;
    case 11: e = "mid-lateral upper lip up"; c.moves(M::LateralUpperLipRise, +1); break;
    case 12: e = "corners up and out"; c.moves(M::CornerRise, +1); c.moves(M::MouthWidth, +1); break;
    case 13: e = "corners up"; c.moves(M::CornerRise, +1); break;
    case 14: e = "mouth wider (the corners' pull back is depth)"; c.moves(M::MouthWidth, +1); break;
    case 15: e = "corners down"; c.moves(M::CornerRise, -1); break;
    case 16: e = "lower lip down"; c.moves(M::LowerLipRise, -1); break;
    case 17: e = "lower lip pushed up"; c.moves(M::LowerLipRise, +1); break;
    case 18: e = "mouth narrower (forward is depth)"; c.moves(M::MouthWidth, -1); break;
    case 20: e = "mouth stretched wider"; c.moves(M::MouthWidth, +1); break;
    case 22: e = "lips funnel forward (depth: not in a front image)"; c.moves(M::MouthWidth, -1); break;
    case 23: e = "red parts narrowed"; c.moves(M::LipHeight, -1); break;
    case 24: e = "lips pressed: red parts narrowed, not wider"; c.moves(M::LipHeight, -1); c.stays(M::MouthWidth, +1); break;
    case 25: e = "lips apart, more than the chin drops"; c.moves(M::LipGap, +1); c.more(M::LipGap, M::ChinRise, -1); break;
    case 26: e = "chin down, lips apart"; c.moves(M::ChinRise, -1); c.moves(M::LipGap, +1); break;
    case 27: e = "mouth stretched open: chin down, lips apart"; c.moves(M::ChinRise, -1); c.moves(M::LipGap, +1); break;
    case 28: e = "lips sucked in: red parts narrowed"; c.moves(M::LipHeight, -1); break;
    case 38: e = "nostrils wider (1.5 mm: below dlib's resolution)"; c.moves(M::NostrilWidth, +1); break;
    case 39: e = "nostrils narrower (1 mm: below dlib's resolution)"; c.moves(M::NostrilWidth, -1); break;
    case 41: e = "upper lid lower, eye still open"; c.moves(M::EyeOpening, -1); c.eyeRatio(0.2, false); break;
    case 42: e = "eye a slit"; c.moves(M::EyeOpening, -1); c.eyeRatio(0.6, true); break;
    // dlib's predictor, trained on open eyes, never brings its lid points
    // together: a closed render reads 35-45 % open (docs/face-landmarks.md).
    case 43: case 45: case 46: e = "eye closed (dlib: under half the neutral opening)"; c.moves(M::EyeOpening, -1); c.eyeRatio(0.5, true); break;
    case 44: e = "squint: eye narrowed"; c.moves(M::EyeOpening, -1); break;
    case 51: e = "face turns to its left (image right)"; c.moves(M::NoseTipX, +1); break;
    case 52: e = "face turns to its right (image left)"; c.moves(M::NoseTipX, -1); break;
    case 53: e = "head up"; c.moves(M::NoseTipRise, +1); break;
    case 54: e = "head down"; c.moves(M::NoseTipRise, -1); break;
    case 55: e = "head tilts to its left (bridge to image right)"; c.moves(M::BridgeX, +1); break;
    case 56: e = "head tilts to its right (bridge to image left)"; c.moves(M::BridgeX, -1); break;
    case 57: e = "head forward: face larger"; c.moves(M::FaceScale, +1); break;
    case 58: e = "head back: face smaller"; c.moves(M::FaceScale, -1); break;
    case 61: e = "eyes turn left (no pupil landmarks)"; break;
    case 62: e = "eyes turn right (no pupil landmarks)"; break;
    case 63: e = "upper lids follow the eyes up"; c.moves(M::UpperLidRise, +1); break;
    case 64: e = "upper lids follow the eyes down"; c.moves(M::UpperLidRise, -1); break;
    default: e = "no expectation for this AU"; return c.done(e, false);
  }
  return c.done(e, dlibCanSee(code));
}

SideMovement sideMovement(const Shape68& r, const Shape68& x) {
  SideMovement out;
  int nl = 0, nr = 0;
  const float mid = r[27].x;
  for (int i = 0; i < 68; ++i) {
    const double d = double(glm::length(x[i] - r[i]));
    if (r[i].x > mid + 1.0f) out.left += d, ++nl;
    if (r[i].x < mid - 1.0f) out.right += d, ++nr;
  }
  if (nl) out.left /= nl;
  if (nr) out.right /= nr;
  return out;
}

}  // namespace facsrig::landmark_check
