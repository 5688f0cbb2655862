#include "render/camera_orbit.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat4x4.hpp>

namespace facsrig::render {

namespace {

struct DepthPlanes {
  float nearPlane, farPlane;
};

// The depth planes of a glm::perspective projection; none for any other kind
// (orthographic, infinite far plane), which orbiting leaves as it is.
std::optional<DepthPlanes> depthPlanesOf(const glm::mat4& p) {
  const std::optional<float> nearPlane = perspectiveNearPlane(p);
  if (!nearPlane) return std::nullopt;
  const DepthPlanes d{*nearPlane, p[3][2] / (p[2][2] + 1.0f)};
  if (!(d.farPlane > d.nearPlane) || !std::isfinite(d.farPlane)) return std::nullopt;
  return d;
}

// The same projection with other depth planes: field of view and aspect kept.
glm::mat4 withDepthPlanes(glm::mat4 p, DepthPlanes d) {
  p[2][2] = -(d.farPlane + d.nearPlane) / (d.farPlane - d.nearPlane);
  p[3][2] = -2.0f * d.farPlane * d.nearPlane / (d.farPlane - d.nearPlane);
  return p;
}

}  // namespace

Camera orbitCamera(const Camera& camera, const glm::vec3& center, float yawDegrees, float pitchDegrees, float zoom) {
  const float pitch = std::clamp(pitchDegrees, -80.0f, 80.0f);
  glm::mat4 turn = glm::rotate(glm::mat4(1.0f), glm::radians(yawDegrees), glm::vec3(0, 1, 0));
  turn = glm::rotate(turn, glm::radians(pitch), camera.right);  // pitch about the framed right axis, then yaw
  Camera c = camera;
  const glm::vec3 offset = glm::vec3(turn * glm::vec4(camera.position - center, 0.0f));
  const float scale = 1.0f / std::clamp(zoom, 0.2f, 10.0f);
  c.position = center + offset * scale;
  // frameBounds puts the depth planes just around the character; they keep
  // their place about the centre as the camera moves in or out, or a zoom
  // past ~1.2x would cut the face at the near plane and one below 1 lose it
  // past the far plane.
  if (const auto planes = depthPlanesOf(camera.projection); planes && scale != 1.0f) {
    const float d = glm::length(offset), moved = d * scale;
    const float before = d - planes->nearPlane, behind = planes->farPlane - d;  // about the centre
    c.projection = withDepthPlanes(camera.projection, {std::max(moved - before, moved * 0.05f), moved + behind});
  }
  c.up = glm::normalize(glm::vec3(turn * glm::vec4(camera.up, 0.0f)));
  c.view = glm::lookAt(c.position, center, c.up);
  c.forward = glm::normalize(center - c.position);
  c.right = glm::normalize(glm::cross(c.forward, c.up));
  c.up = glm::cross(c.right, c.forward);
  return c;
}

Camera placeInRegion(const Camera& camera, int left, int regionWidth, int fullWidth) {
  if (fullWidth <= 0 || regionWidth >= fullWidth) return camera;
  const float s = float(regionWidth) / float(fullWidth);
  // Region NDC x in [-1, 1] -> window NDC [2 left / W - 1, 2 (left + w) / W - 1].
  const float t = (2.0f * float(left) + float(regionWidth)) / float(fullWidth) - 1.0f;
  glm::mat4 fit(1.0f);
  fit[0][0] = s;
  fit[3][0] = t;  // times clip w: a shift after the perspective divide
  Camera c = camera;
  c.projection = fit * camera.projection;
  return c;
}

}  // namespace facsrig::render
