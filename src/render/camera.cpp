#include "render/camera.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace facsrig::render {

std::optional<float> perspectiveNearPlane(const glm::mat4& p) {
  if (p[2][3] != -1.0f || p[3][3] != 0.0f) return std::nullopt;
  const float nearPlane = p[3][2] / (p[2][2] - 1.0f);
  if (!(nearPlane > 0.0f)) return std::nullopt;
  return nearPlane;
}

std::optional<CameraView> cameraViewByName(std::string_view name) {
  if (name == "front") return CameraView::Front;
  if (name == "three-quarter" || name == "threequarter" || name == "3/4") return CameraView::ThreeQuarter;
  if (name == "profile" || name == "side") return CameraView::Profile;
  return std::nullopt;
}

std::string_view cameraViewName(CameraView v) {
  switch (v) {
    case CameraView::Front: return "front";
    case CameraView::ThreeQuarter: return "three-quarter";
    case CameraView::Profile: return "profile";
  }
  return "front";
}

Camera frameBounds(const model::Bounds& bounds, CameraView view, float aspect, float fovDeg) {
  model::Bounds b = bounds;
  if (b.empty) {
    b.add(glm::vec3(-1.0f));
    b.add(glm::vec3(1.0f));
  }
  const float yaw = view == CameraView::Front ? 0.0f : view == CameraView::ThreeQuarter ? 35.0f : 90.0f;
  const float a = glm::radians(yaw);
  Camera c;
  c.forward = glm::normalize(glm::vec3(-std::sin(a), -0.04f, -std::cos(a)));  // a touch from above
  c.right = glm::normalize(glm::cross(c.forward, glm::vec3(0, 1, 0)));
  c.up = glm::cross(c.right, c.forward);
  // The box's extent in camera axes decides the distance that fits it.
  const glm::vec3 center = b.center();
  float halfW = 0, halfH = 0, halfD = 0;
  for (int k = 0; k < 8; ++k) {
    const glm::vec3 d = b.corner(k) - center;
    halfW = std::max(halfW, std::abs(glm::dot(d, c.right)));
    halfH = std::max(halfH, std::abs(glm::dot(d, c.up)));
    halfD = std::max(halfD, std::abs(glm::dot(d, c.forward)));
  }
  const float margin = 1.08f;
  const float t = std::tan(glm::radians(fovDeg) * 0.5f);
  aspect = std::max(aspect, 1e-3f);
  const float dist = std::max(halfH * margin / t, halfW * margin / (t * aspect)) + halfD;
  c.position = center - c.forward * dist;
  c.view = glm::lookAt(c.position, center, c.up);
  // The planes sit just around the framed depth, and hold the box's
  // bounding sphere as well: turned about its centre (the panel's orbit), a
  // wide, shallow model reaches far past its framed depth. A head-shaped
  // box gets nothing from the sphere, so its frames keep their planes.
  const float radius = glm::length(b.max - b.min) * 0.5f * 1.05f;
  const float nearPlane = std::max(std::min(dist - halfD * 2.5f, dist - radius), dist * 0.05f);
  const float farPlane = std::max(dist + halfD * 3.0f + 0.01f, dist + radius);
  c.projection = glm::perspective(glm::radians(fovDeg), aspect, nearPlane, farPlane);
  return c;
}

}  // namespace facsrig::render
