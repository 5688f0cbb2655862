// The facial rig: Action Unit morph targets from bone poses and landmark fields.
#pragma once
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "head.hpp"

namespace facegen {

struct Target {
  std::string name;
  std::vector<glm::vec3> d;  // per topological vertex, decimetres
};

// Landmarks of the left side (x > 0); the right side mirrors x.
struct Landmarks {
  glm::vec3 eye, browInner, browMid, browOuter, mouthCorner, mouthCentre, upperLip, lowerLip,
      chin, noseWing, noseTip, cheek, jawPivot, glabella, forehead;
  float eyeRadius = 0.12f;
};

Landmarks findLandmarks(const Head& h);

// Linear blend skinning of a pose: per bone a rotation (axis, degrees) about its head
// joint and a translation; children follow their parents.
struct BonePose {
  int bone = -1;
  glm::vec3 axis{1, 0, 0};
  float degrees = 0;
  glm::vec3 translate{0.0f};
};
std::vector<glm::vec3> skinPose(const Surf& s, const BoneTable& bones,
                                const std::vector<glm::vec3>& jointHeads,
                                const std::vector<BonePose>& pose);

std::vector<Target> buildTargets(const Head& h, const std::vector<glm::vec3>& jointHeads);

// Names of all targets in output order.
std::vector<std::string> targetNames();

// Helpers, exposed for tests.
// Index of each vertex's mirror twin (x -> -x) within tol, or -1.
std::vector<int> mirrorMap(const std::vector<glm::vec3>& P, float tol);
float smoothstep(float e0, float e1, float x);
glm::vec3 closeOnSphere(const glm::vec3& p, const glm::vec3& centre, float dElevation);

}  // namespace facegen
