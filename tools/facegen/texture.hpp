// Procedural textures baked into the head's uv layout, and the eye's iris map.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "head.hpp"

namespace facegen {

struct Image {
  int w = 0, h = 0, comp = 3;
  std::vector<unsigned char> px;
};
std::vector<unsigned char> encodePng(const Image& img);

struct Textures {
  std::vector<unsigned char> skin, eye;
  std::vector<std::pair<std::string, std::vector<unsigned char>>> wrinkles;  // target -> PNG
};

// pos/nrm/tan: the flat (render) layout in the head's frame; positions for baking come from h.surf.
Textures makeTextures(const Head& h, const Flat& fl, const std::vector<glm::vec3>& pos,
                      const std::vector<glm::vec3>& nrm, const std::vector<glm::vec4>& tan);

// Eye uvs: the front pole at (0.5, 0.5), angle from the axis to the radius (sqrt-spaced).
std::vector<glm::vec2> eyeUv(const Eye& e);
glm::vec2 eyeUvOf(const glm::vec3& dir);

// Deterministic value noise in [0, 1].
float valueNoise(const glm::vec3& p);

// Masks shared by the texture and the face classification (positions in decimetres).
float browMask(const glm::vec3& p);
float lipMask(const Head& h, int v);
// Eyebrow hair coverage in [0, 1] (strokes), to be multiplied by browMask.
float browHair(const glm::vec3& p);

}  // namespace facegen

namespace facegen {
// Sort the refined skin faces into skin, lips, brows and mouth cavity.
void classifyFaces(Head& h);
}  // namespace facegen
