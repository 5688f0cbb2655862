// Portrait cameras that frame a model automatically from its bounds.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <string_view>

#include "model/model.hpp"

namespace facsrig::render {

enum class CameraView { Front, ThreeQuarter, Profile };
std::optional<CameraView> cameraViewByName(std::string_view name);  // front, three-quarter, profile
std::string_view cameraViewName(CameraView v);

struct Camera {
  glm::mat4 view{1.0f}, projection{1.0f};
  glm::vec3 position{0, 0, 1};
  glm::vec3 forward{0, 0, -1}, right{1, 0, 0}, up{0, 1, 0};
};

// The near plane (its distance from the eye) of a glm::perspective
// projection; none for any other kind of projection, or a plane not in front.
std::optional<float> perspectiveNearPlane(const glm::mat4& projection);

// A camera looking at the bounds' centre (model faces +Z, +Y up): front from
// +Z, three-quarter 35 degrees toward the face's left (+X), profile from +X.
// The whole box fits with a small margin at the given aspect (width/height).
Camera frameBounds(const model::Bounds& bounds, CameraView view, float aspect, float verticalFovDegrees = 22.0f);

}  // namespace facsrig::render
