#include "targets.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/quaternion.hpp>

namespace facegen {

float neckWeight(float y, float yLow, float yHigh) {
  const float t = std::clamp((y - yLow) / (yHigh - yLow), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

std::vector<glm::vec3> neckRotation(const std::vector<glm::vec3>& p, glm::vec3 pivot, glm::vec3 axis, float degrees,
                                    float yLow, float yHigh) {
  std::vector<glm::vec3> d(p.size());
  const glm::vec3 a = glm::normalize(axis);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const float w = neckWeight(p[i].y, yLow, yHigh);
    // The angle (not the position) is blended, so the neck twists instead of shearing.
    const glm::quat q = glm::angleAxis(glm::radians(degrees * w), a);
    d[i] = pivot + q * (p[i] - pivot) - p[i];
  }
  return d;
}

std::vector<glm::vec3> neckCounterRotation(const std::vector<glm::vec3>& p, glm::vec3 pivot, glm::vec3 axis,
                                           float degrees, float yLow, float yHigh) {
  std::vector<glm::vec3> d(p.size());
  const glm::vec3 a = glm::normalize(axis);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const float w = neckWeight(p[i].y, yLow, yHigh);
    const glm::quat q = glm::angleAxis(glm::radians(degrees * (w - 1.0f)), a);
    d[i] = pivot + q * (p[i] - pivot) - p[i];
  }
  return d;
}

std::vector<glm::vec3> neckCounterTranslation(const std::vector<glm::vec3>& p, glm::vec3 offset, float yLow, float yHigh) {
  std::vector<glm::vec3> d(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) d[i] = offset * (neckWeight(p[i].y, yLow, yHigh) - 1.0f);
  return d;
}

std::vector<glm::vec3> neckTranslation(const std::vector<glm::vec3>& p, glm::vec3 offset, float yLow, float yHigh) {
  std::vector<glm::vec3> d(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) d[i] = offset * neckWeight(p[i].y, yLow, yHigh);
  return d;
}

std::vector<glm::vec3> nostrilWing(const std::vector<glm::vec3>& p, const std::vector<bool>& movable, glm::vec3 ala,
                                   float sigma, float amount, float depth) {
  std::vector<glm::vec3> d(p.size(), glm::vec3(0.0f));
  const float side = ala.x >= 0.0f ? 1.0f : -1.0f;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!movable[i] || p[i].z < ala.z - depth || p[i].x * side < 0.0f) continue;
    const glm::vec3 r = p[i] - ala;
    const float w = std::exp(-glm::dot(r, r) / (2.0f * sigma * sigma));
    if (w < 1e-4f) continue;
    d[i] = glm::vec3(side * amount * w, 0.0f, 0.0f);
  }
  return d;
}

}  // namespace facegen
