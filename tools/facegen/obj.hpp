// Wavefront OBJ reading for ICT-FaceKit's FaceXModel files: positions, texture
// coordinates and polygon faces (triangles and quads), nothing else. Errors
// name the file and the line ("neutral.obj:120: face index 99999 out of range").
#pragma once
#include <array>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

namespace facegen {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct ObjFace {
  std::array<int, 4> v{}, t{};  // 0-based; t = -1 when the face has no uvs
  int n = 3;                    // 3 or 4 corners
};

struct ObjMesh {
  std::vector<glm::vec3> v;
  std::vector<glm::vec2> vt;
  std::vector<ObjFace> f;
};

// Whole OBJ: v, vt, f (v, v/vt, v/vt/vn, v//vn). Polygons with more than four
// corners are refused (ICT has none). Comments, usemtl, g, s, o are ignored.
ObjMesh parseObj(std::string_view text, const std::string& name);
// Only the `v` lines, checked against the expected count (the shapes and
// identities share the neutral mesh's vertex order).
std::vector<glm::vec3> parseObjPositions(std::string_view text, const std::string& name, std::size_t expected);

std::string readTextFile(const std::string& path);

}  // namespace facegen
