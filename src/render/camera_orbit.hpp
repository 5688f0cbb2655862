// Moving a framed portrait camera by hand (the panel's mouse orbit and zoom)
// and fitting it into part of the window (the face beside the panel).
#pragma once

#include <glm/vec3.hpp>

#include "render/camera.hpp"

namespace facsrig::render {

// Turns `camera` around `center` by yaw (degrees, about +Y) and pitch
// (degrees, about the camera's right axis), then moves it toward the centre
// by `zoom` (1 = as framed, 2 = half the distance).
Camera orbitCamera(const Camera& camera, const glm::vec3& center, float yawDegrees, float pitchDegrees, float zoom);

// Shifts and narrows the projection so a camera framed for a region
// [left, left + regionWidth) of a window `fullWidth` pixels wide draws there
// when the whole window is the viewport.
Camera placeInRegion(const Camera& camera, int left, int regionWidth, int fullWidth);

}  // namespace facsrig::render
