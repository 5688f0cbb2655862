// What facegen reads from an extracted FaceXModel/ folder: the neutral mesh
// with its parts, the expression shapes as deltas and the identity modes.
#pragma once
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "ict.hpp"
#include "obj.hpp"

namespace facegen {

constexpr float kToMetres = 0.01f;  // ICT is in centimetres

// One morph target before it becomes glTF: a delta per OBJ vertex.
struct Shape {
  std::string name;
  std::vector<glm::vec3> d;  // cm, per OBJ vertex
};

struct FaceInput {
  ObjMesh mesh;                                       // the neutral mesh, cm
  std::vector<Part> parts;                            // per polygon
  std::vector<std::vector<std::size_t>> partFaces;    // per Part: its polygons
  std::vector<Shape> shapes;                          // ICT's expressions, cheekRaiser and pupils
  std::vector<std::vector<glm::vec3>> identity;       // kIdentityModes deltas, metres
};

// Throws InputError naming the file (and line) of anything malformed.
FaceInput readFaceInput(const std::string& dir);

// The OBJ vertices the polygons of part `p` use, ascending.
std::vector<std::size_t> partVertices(const FaceInput& in, Part p);

}  // namespace facegen
