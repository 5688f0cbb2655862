// The face frame measured on the neutral mesh: landmarks, eyeball centres,
// gaze axes and radii. Textures and generated targets are placed with it.
#pragma once
#include "bake.hpp"
#include "face_input.hpp"

namespace facegen {

FaceFrame measureFaceFrame(const FaceInput& in);

// The head pose pivot about the upper neck (cm): below and behind the ears.
glm::vec3 neckPivot(const FaceFrame& fr);

}  // namespace facegen
