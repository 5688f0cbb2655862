// The glTF mesh, nodes and scene of the head: one primitive per material, all
// sharing the vertex attributes and the sparse morph targets; node "head" at
// the neck pivot and the camera's framing box "frame".
#pragma once
#include <cstddef>
#include <vector>

#include "bake.hpp"
#include "face_input.hpp"
#include "glb.hpp"
#include "head_triangles.hpp"

namespace facegen {

constexpr float kSparseThreshold = 1e-3f;  // cm: deltas of 0.01 mm or less are dropped

// The render vertices of the head, metres about the pivot.
struct HeadVertices {
  std::vector<glm::vec3> position, normal;
  std::vector<glm::vec3> objNormals;  // neutral normals per OBJ vertex (cm mesh)
};
HeadVertices headVertices(const ObjMesh& m, const Layout& lay, glm::vec3 pivot);

struct HeadMeshReport {
  std::size_t sparseEntries = 0, triangles = 0, primitives = 0;
  float maxDropped = 0.0f;  // cm
};
HeadMeshReport addHeadMesh(GlbBuilder& g, const ObjMesh& m, const Layout& lay, const HeadVertices& hv,
                           const std::vector<Shape>& shapes, const TrianglesByMaterial& tri);

void addHeadNodes(GlbBuilder& g, const ObjMesh& m, const FaceFrame& fr, glm::vec3 pivot);

}  // namespace facegen
