// ICT-FaceKit's "ICT Face Model Light" as the generator sees it: the neutral
// mesh (centimetres), its parts (polygon ranges from ICT's README), the
// expression shapes and identity modes, and the pieces that turn them into
// glTF data (unwelded render vertices, smooth normals, sparse deltas,
// quantised identity modes).
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "obj.hpp"

namespace facegen {

// The 17 geometries of ICT's README; eyeballs are split into sclera and iris
// because they get different materials.
enum Part : int {
  kFace, kHeadNeck, kMouthSocket, kEyeSocketL, kEyeSocketR, kGumsTongue, kTeeth,
  kScleraL, kIrisL, kScleraR, kIrisR, kLacrimalL, kLacrimalR, kEyeBlendL, kEyeBlendR,
  kOcclusionL, kOcclusionR, kLashesL, kLashesR, kPartCount
};
const char* partName(Part p);

// ICT's topology: 26,719 vertices, 26,384 polygons.
constexpr std::size_t kIctVertices = 26719, kIctFaces = 26384;
// Polygon -> part, from the README's polygon index ranges. Throws InputError
// when the face count is not ICT's.
std::vector<Part> ictFaceParts(std::size_t faceCount, const std::string& source);

// ICT's 68 Multi-PIE landmark vertex indices (README, 0-based).
extern const std::array<int, 68> kLandmarks;

// Names of ICT's expression shapes (vertex_indices.json order) and extras.
std::vector<std::string> ictExpressionNames();
extern const char* const kPupilShapes[2];
constexpr int kIdentityModes = 100;

// Render layout: one glTF vertex per distinct (position, uv) pair, in order
// of first use in ICT's faces; triangles per part (quads split along the 0-2
// diagonal). The glb's final numbering comes later (vertex_order.hpp).
struct Layout {
  std::vector<std::uint32_t> topo;  // render vertex -> OBJ vertex
  std::vector<glm::vec2> uv;        // glTF convention (v down), tile offset kept in u
  std::array<std::vector<std::uint32_t>, kPartCount> triangles;
};
Layout buildLayout(const ObjMesh& m, const std::vector<Part>& parts);

// Area-weighted smooth normals per OBJ vertex (seams between parts are
// shared vertices, so they shade smoothly).
std::vector<glm::vec3> vertexNormals(const std::vector<ObjFace>& faces, const std::vector<glm::vec3>& p);

// A morph target in render vertices: only vertices whose OBJ vertex moves by
// more than `threshold` (same unit as the deltas) are kept.
struct SparseTarget {
  std::vector<std::uint32_t> index;
  std::vector<glm::vec3> position, normal;
  float maxDropped = 0.0f;  // largest delta left out
};
SparseTarget sparseTarget(const Layout& l, const std::vector<glm::vec3>& dp, const std::vector<glm::vec3>& dn,
                          float threshold);

// Connected components of `faces` (sharing vertices): component id per listed face.
std::vector<int> faceComponents(const ObjMesh& m, const std::vector<std::size_t>& faces);

// One identity mode quantised per mode: int8 when its step keeps the error
// below `maxError`, else int16. value = q * scale.
struct QuantisedMode {
  int bytes = 1;  // 1 or 2
  float scale = 0.0f;
  std::vector<std::int16_t> q;  // 3 per vertex
  float maxError = 0.0f;        // measured
};
QuantisedMode quantiseMode(const std::vector<glm::vec3>& delta, float maxError);

}  // namespace facegen
