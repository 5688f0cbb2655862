#include "plugins/streams/head_pose.hpp"

#include <algorithm>
#include <cmath>
#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtx/euler_angles.hpp>

#include "core/au_catalog.hpp"
#include "core/intensity.hpp"

namespace facsrig::plugins::streams {
namespace {

struct Pair {
  const char* positive;  // AU for a positive angle
  const char* negative;
  double positiveDegrees, negativeDegrees;  // at intensity 5
};
constexpr Pair kYaw{"AU51", "AU52", 45.0, 45.0};
constexpr Pair kPitch{"AU53", "AU54", 25.0, 30.0};
constexpr Pair kRoll{"AU55", "AU56", 25.0, 25.0};

void addPair(const Pair& p, double degrees, std::vector<core::AuValue>& out) {
  const double pos = std::clamp(degrees / p.positiveDegrees * core::kMaxIntensity, 0.0, core::kMaxIntensity);
  const double neg = std::clamp(-degrees / p.negativeDegrees * core::kMaxIntensity, 0.0, core::kMaxIntensity);
  out.push_back({*core::channelByName(p.positive), std::isfinite(pos) ? pos : 0.0});
  out.push_back({*core::channelByName(p.negative), std::isfinite(neg) ? neg : 0.0});
}

double angleOf(const Pair& p, const std::vector<double>& v) {
  const double pos = v[*core::channelByName(p.positive)], neg = v[*core::channelByName(p.negative)];
  return pos / core::kMaxIntensity * p.positiveDegrees - neg / core::kMaxIntensity * p.negativeDegrees;
}

}  // namespace

std::vector<core::AuValue> headAus(const HeadAngles& a) {
  std::vector<core::AuValue> out;
  addPair(kYaw, a.yaw, out);
  addPair(kPitch, a.pitch, out);
  addPair(kRoll, a.roll, out);
  return out;
}

HeadAngles headAngles(const std::vector<double>& v) {
  if (v.size() < core::channelCount()) return {};
  return {angleOf(kYaw, v), angleOf(kPitch, v), angleOf(kRoll, v)};
}

glm::quat headQuat(const HeadAngles& a) {
  const glm::mat4 m = glm::eulerAngleYXZ(float(glm::radians(a.yaw)), float(glm::radians(-a.pitch)),
                                         float(glm::radians(-a.roll)));
  return glm::quat_cast(m);
}

HeadAngles headAngles(const glm::quat& q) {
  float y = 0, x = 0, z = 0;
  glm::extractEulerAngleYXZ(glm::mat4_cast(glm::normalize(q)), y, x, z);
  return {glm::degrees(double(y)), -glm::degrees(double(x)), -glm::degrees(double(z))};
}

}  // namespace facsrig::plugins::streams
