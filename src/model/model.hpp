// A glTF 2.0 character as the renderer needs it, on the CPU: vertex streams
// with sparse morph deltas, primitives, materials, decoded textures and the
// node hierarchy. Loading (gltf_loader.hpp) validates everything, so the
// renderer can trust every index in here.
#pragma once

#include <cstdint>
#include <functional>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <glm/gtc/type_precision.hpp>
#include <string>
#include <vector>

namespace facsrig::model {

struct Texture {
  std::string name;
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4, first row at the top
  bool clampS = false, clampT = false;
  bool nearest = false;  // sampler asks for NEAREST magnification
};

enum class AlphaMode : std::uint8_t { Opaque, Mask, Blend };

struct Material {
  std::string name;
  glm::vec4 baseColor{1, 1, 1, 1};
  int baseColorTexture = -1;  // index into Model::textures
  int normalTexture = -1;
  float normalScale = 1.0f;
  float roughness = 1.0f, metallic = 1.0f;
  glm::vec3 emissive{0, 0, 0};
  AlphaMode alphaMode = AlphaMode::Opaque;
  float alphaCutoff = 0.5f;
  bool doubleSided = false;
};

// One morph target of a vertex stream, stored sparsely: only vertices that
// move (dense accessors are thinned to their non-zero deltas on load).
struct MorphDelta {
  std::vector<std::uint32_t> vertex;
  std::vector<glm::vec3> position;
  std::vector<glm::vec3> normal;  // empty when the target has no NORMAL deltas
};

// Vertices shared by one or more primitives (glTF primitives that point at
// the same accessors share one stream, so they are blended once).
struct VertexStream {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;   // generated (flat-averaged) when absent
  std::vector<glm::vec2> uvs;       // zeros when absent
  std::vector<glm::vec4> tangents;  // empty when absent
  std::vector<MorphDelta> targets;  // one per Mesh::targetNames entry
  // Skinning (JOINTS_0, WEIGHTS_0): four joints per vertex, indices into the
  // skin of the node that shows the mesh, weights summing to 1. Empty when
  // the stream has none.
  std::vector<glm::u16vec4> joints;
  std::vector<glm::vec4> weights;
};

struct Primitive {
  std::size_t stream = 0;
  std::vector<std::uint32_t> indices;  // triangle list
  int material = -1;                   // -1: the default material
};

// facsrig extension (mesh.extras.wrinkleMap, docs/face.md "Wrinkle map"):
// one tangent-space normal map holding every crease of the mesh at full
// depth, faded in per vertex. A region is a smooth per-vertex mask driven by
// a few morph targets; a vertex's wrinkle amount is min(1, sum over regions
// of mask x clamp(sum of gain x target weight, 0, 1)) (render/wrinkle_amounts).
struct WrinkleDrive {
  std::size_t target = 0;
  float gain = 1.0f;
};
struct WrinkleRegion {
  std::string name;
  std::vector<WrinkleDrive> drives;
  std::vector<std::uint32_t> vertex;  // the mask, sparse: vertices with a weight > 0
  std::vector<float> weight;          // in (0, 1], one per vertex entry
};
struct WrinkleMap {
  int texture = -1;  // index into Model::textures; -1: the mesh has no wrinkle map
  std::vector<WrinkleRegion> regions;
};

struct Mesh {
  std::string name;
  std::vector<std::string> targetNames;  // mesh.extras.targetNames, else "target0".. 
  std::vector<float> defaultWeights;
  std::vector<VertexStream> streams;
  std::vector<Primitive> primitives;
  WrinkleMap wrinkleMap;  // masks index the vertices of every stream (one count)
};

// A glTF skin: the joints (node indices) that move a skinned mesh, each with
// the inverse of its world matrix in the bind pose.
struct Skin {
  std::string name;
  std::vector<int> joints;
  std::vector<glm::mat4> inverseBind;  // one per joint (identity when the file gives none)
};

// Joint matrices of `skin` for the nodes' world matrices: world[joint] x
// inverse bind. A vertex moves by blendJoints of them: the sum of weight x
// matrix over its joints (joints with no weight are skipped).
std::vector<glm::mat4> jointMatrices(const Skin& skin, const std::vector<glm::mat4>& world);
glm::mat4 blendJoints(const std::vector<glm::mat4>& joints, glm::u16vec4 index, glm::vec4 weight);

struct Node {
  std::string name;
  int parent = -1;
  std::vector<int> children;
  int mesh = -1;
  int skin = -1;  // index into Model::skins; with a skin the node's own transform is not applied
  glm::vec3 translation{0, 0, 0};
  glm::quat rotation{1, 0, 0, 0};
  glm::vec3 scale{1, 1, 1};
  bool hasMatrix = false;
  glm::mat4 matrix{1.0f};
  glm::mat4 localMatrix() const;  // rest pose
};

struct Bounds {
  glm::vec3 min{0}, max{0};
  bool empty = true;
  void add(const glm::vec3& p);
  glm::vec3 center() const { return (min + max) * 0.5f; }
  glm::vec3 size() const { return max - min; }
  // Corner k (0-7) of the box: bit 0 picks max.x over min.x, bit 1 y, bit 2 z.
  glm::vec3 corner(int k) const {
    return {(k & 1) ? max.x : min.x, (k & 2) ? max.y : min.y, (k & 4) ? max.z : min.z};
  }
};

struct Model {
  std::string source;  // file name, for messages
  std::vector<Mesh> meshes;
  std::vector<Node> nodes;
  std::vector<Skin> skins;
  std::vector<int> roots;  // scene root nodes
  std::vector<Material> materials;
  std::vector<Texture> textures;

  // World matrices of every node in the rest pose.
  std::vector<glm::mat4> restWorldMatrices() const;
  // The one walk of the node tree, parents before children from the roots:
  // out[n] = world[parent] * local(n). The renderer passes its posed local
  // matrices; nodes not under a root keep the identity.
  void worldMatrices(const std::function<glm::mat4(std::size_t node)>& local, std::vector<glm::mat4>& out) const;
  // Bounds of all mesh vertices in the rest pose, world space.
  Bounds restBounds() const;
  // What cameras frame: the box of an empty node named "frame" (translation
  // = centre, scale = half extent, world space) when the model has one - the
  // default head uses it to centre the face with head and neck in view -
  // else restBounds().
  Bounds framingBounds() const;
  std::size_t vertexCount() const;
  std::size_t triangleCount() const;
  int findNode(const std::string& name) const;  // -1 when absent
};

}  // namespace facsrig::model
