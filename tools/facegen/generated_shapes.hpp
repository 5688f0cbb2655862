// The morph targets facegen adds to ICT's: head pose (neck counter-motion),
// eyeball turns and nostril wings (docs/face.md, targets 38-39 and 53-64).
#pragma once
#include "bake.hpp"
#include "face_input.hpp"

namespace facegen {

// Appends the generated shapes to `shapes` in their glTF order.
void addGeneratedShapes(const FaceInput& in, const FaceFrame& fr, glm::vec3 pivot, std::vector<Shape>& shapes);

// Which side ICT calls _L, printed (facsrig's L is the character's left, +x).
void reportBlinkSide(const std::vector<Shape>& shapes, const std::vector<glm::vec3>& neutral);

}  // namespace facegen
