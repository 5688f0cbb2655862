// Morph targets made from the geometry where ICT has no shape: head pose
// (the head and upper neck turn about a neck pivot, the neck's cut stays)
// and the nostril wings (AU38, AU39). Deltas per OBJ vertex, centimetres.
#pragma once
#include <vector>

#include <glm/glm.hpp>

namespace facegen {

// Weight of the head's motion at height y: 0 at or below yLow (the neck's
// cut stays put), 1 at or above yHigh, smooth in between.
float neckWeight(float y, float yLow, float yHigh);

// Each vertex rotated about `pivot` by `degrees` x neckWeight about `axis`.
std::vector<glm::vec3> neckRotation(const std::vector<glm::vec3>& p, glm::vec3 pivot, glm::vec3 axis, float degrees,
                                    float yLow, float yHigh);
// The head node turns rigidly about the pivot; these counter-deltas turn
// each vertex back by (1 - neckWeight) of the angle, so node rotation R plus
// the delta gives neckRotation's result: the neck's cut stays put and only
// the neck needs a morph target.
std::vector<glm::vec3> neckCounterRotation(const std::vector<glm::vec3>& p, glm::vec3 pivot, glm::vec3 axis,
                                           float degrees, float yLow, float yHigh);
std::vector<glm::vec3> neckCounterTranslation(const std::vector<glm::vec3>& p, glm::vec3 offset, float yLow, float yHigh);
// Each vertex moved by `offset` x neckWeight.
std::vector<glm::vec3> neckTranslation(const std::vector<glm::vec3>& p, glm::vec3 offset, float yLow, float yHigh);

// Nostril wing pushed sideways: skin within a Gaussian of `sigma` around
// `ala` (a point on the wing) moves by `amount` along +x/-x away from the
// midline (negative amount: toward it). Only vertices flagged in `movable`
// and in front of the wing's back (z > ala.z - depth) move.
std::vector<glm::vec3> nostrilWing(const std::vector<glm::vec3>& p, const std::vector<bool>& movable, glm::vec3 ala,
                                   float sigma, float amount, float depth);

}  // namespace facegen
