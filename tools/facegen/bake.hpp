// Textures baked into ICT's uv layout: every texel of a face's uv triangle
// gets the 3D position (neutral mesh, cm) it maps to, and a procedural
// function of that position gives its colour. So features defined in 3D
// (brows from ICT's brow landmarks, lips from the lip contour) land in the
// right place of ICT's layout and move with the skin.
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include <glm/glm.hpp>

#include "ict.hpp"

namespace facegen {

struct Image {
  int w = 0, h = 0, comp = 4;
  std::vector<std::uint8_t> px;
};
std::vector<std::uint8_t> encodePng(const Image& img);

// Deterministic value noise in [0, 1] and a few octaves of it.
float valueNoise(const glm::vec3& p);
float fbm(const glm::vec3& p, int octaves);

struct Texel {
  glm::vec3 p;  // position
  glm::vec3 n;  // normal
  float s;      // per-vertex scalar, interpolated (0 when none given)
  glm::vec2 uv; // OBJ uv, tile offset removed
  // Unit directions in which glTF u and v (v down) grow on the texel's
  // triangle: the frame tangent-space maps are baked in (the renderer's
  // wrinkle map derives the same frame from screen derivatives).
  glm::vec3 gu, gv;
};
using Shade = std::function<glm::vec4(const Texel&)>;  // linear RGBA in [0, 1]

// Rasterises `faces` of `m` into uv tile `tile` (u in [tile, tile + 1]),
// size x size texels, then grows the filled area by a few texels so
// mipmaps do not bleed the background in. Colour is stored sRGB-encoded
// when `srgb` (alpha always linear).
Image bake(const ObjMesh& m, const std::vector<glm::vec3>& normals, const std::vector<std::size_t>& faces, int tile,
           int size, int comp, bool srgb, const Shade& shade, const std::vector<float>* scalar = nullptr);

// What the procedural textures need to know about the face (cm).
struct FaceFrame {
  std::array<glm::vec3, 68> lm;  // ICT's 68 landmarks on the neutral mesh
  glm::vec3 eyeCentre[2];        // sclera centres, [0] left (+x), [1] right
  glm::vec3 eyeAxis[2];          // gaze direction at rest
  float eyeRadius[2] = {1.2f, 1.2f};
  float irisRadius[2] = {0.6f, 0.6f};  // the iris's largest distance from the axis
};

glm::vec4 skinColour(const FaceFrame& f, const Texel& t);
glm::vec4 scleraColour(const FaceFrame& f, const Texel& t);
glm::vec4 irisColour(const FaceFrame& f, const Texel& t);
glm::vec4 occlusionColour(const FaceFrame& f, const Texel& t);
// Lash strands; t.s is 0 at the lid (root) and 1 at the tips.
glm::vec4 lashColour(const Texel& t);

}  // namespace facegen
