// Assembling the head: cut, refine, classify, and the eyes.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "mh_data.hpp"

namespace facegen {

enum Part : int { kSkin = 0, kLips, kBrows, kCavity, kLashes, kTeeth, kTongue, kPartCount };
const char* partMaterial(Part p);

using Weights = std::vector<std::pair<int, float>>;  // (bone, weight), sorted by bone

// A surface with topological vertices (positions, skin weights) and per-corner uvs.
struct Surf {
  std::vector<glm::vec3> P;
  std::vector<Weights> W;
  std::vector<int> vpart;  // part of the vertex (skin, lashes, teeth, tongue...)
  std::vector<int> lowerTeeth;  // 1 when the vertex belongs to the lower teeth
  std::vector<glm::vec2> UV;
  struct Face {
    std::array<int, 4> v{}, uv{};
    int part = kSkin;
  };
  std::vector<Face> F;
};

// One bilinear refinement step (each quad into four) of the faces with part < kLashes.
Surf subdivide(const Surf& s);

// Weight of a named bone (and optionally of all its descendants) at a vertex.
struct BoneTable {
  std::vector<std::string> names;
  std::vector<int> parent;
  int find(const std::string& n) const;
  bool isDescendant(int b, int ancestor) const;
};

// Render-ready vertex layout: unique (topological vertex, uv) pairs.
struct Flat {
  std::vector<int> topo;
  std::vector<glm::vec2> uv;
  std::vector<std::vector<unsigned>> indices;  // per part, triangles
};
Flat flatten(const Surf& s);

// Smooth vertex normals per topological vertex (area weighted).
std::vector<glm::vec3> topoNormals(const Surf& s, const std::vector<glm::vec3>& P);
// Tangents (xyz, handedness w) for the flat layout.
std::vector<glm::vec4> tangents(const Flat& f, const std::vector<glm::vec3>& pos,
                                const std::vector<glm::vec3>& nrm);

struct Eye {
  glm::vec3 centre{};            // decimetres
  std::vector<glm::vec3> P;      // decimetres, world
  std::vector<glm::vec2> UV;     // generated (iris map)
  std::vector<unsigned> ball, cornea;  // triangles
};

struct HeadInput {
  BaseMesh base;
  Proxy eyes, teeth, tongue;
  std::string baseFile, eyesFile, teethFile, tongueFile;
};

struct Head {
  Surf surf;
  BoneTable bones;
  Eye eyeL, eyeR;
  glm::vec3 atlas{};  // neck pivot (decimetres)
  float neckCutY = 0;
};

Head buildHead(const HeadInput& in);

}  // namespace facegen
