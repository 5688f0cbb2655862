// Small real glTF test models, written at test time: a GLB writer over
// nlohmann::json (dense and sparse accessors) and the scenes the tests use.
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace facsrig::test {

class GlbBuilder {
 public:
  GlbBuilder();
  int bufferView(const void* data, std::size_t bytes);
  int vec3Accessor(const std::vector<glm::vec3>& v, bool withBounds);
  int indexAccessor(const std::vector<std::uint32_t>& v);
  // A sparse VEC3 accessor of `count` elements, zero except at `indices`.
  int sparseVec3(std::size_t count, const std::vector<std::uint32_t>& indices, const std::vector<glm::vec3>& values);
  nlohmann::json& doc() { return j_; }
  std::vector<std::uint8_t> build() const;

 private:
  nlohmann::json j_;
  std::vector<std::uint8_t> bin_;
};

// A dark back plane (z = 0, 2 x 2) and a white panel in front of it
// (z = 0.05, x -0.3..0.1, y -0.2..0.2). Morph targets are named `targets`;
// `panelMoves[i]` is the panel's offset for target i (zero: the target moves nothing).
struct PanelScene {
  std::vector<std::string> targets{"shift"};
  std::vector<glm::vec3> panelMoves{{0.4f, 0.0f, 0.0f}};
  bool sparse = false;  // panel deltas as sparse (else dense) accessors
  bool backPlane = true;  // false: the panel alone, framed by a 2 x 2 x 2 "frame" node
};
std::vector<std::uint8_t> panelGlb(const PanelScene& scene);

inline const glm::vec3 kPanelMin{-0.3f, -0.2f, 0.05f}, kPanelMax{0.1f, 0.2f, 0.05f};

// A white bar (x -0.1..0.1, y -0.5..0.5, z 0.05, facing +z; rows at y = -0.5,
// -0.25, 0, 0.25, 0.5) skinned to two joints: "root" (node 0, at y = -0.5)
// holds the lower half, "tip" (node 1, its child, at y = 0) the upper, the
// middle row half and half. The mesh node "bar" (node 2) sits at `barOffset`,
// which glTF says a skinned mesh ignores. The top row's weight is `topWeight`
// on "tip" (weights are normalised on load). Filled into `b`, so a test can
// spoil the JSON before building.
struct SkinnedBar {
  glm::vec3 barOffset{5.0f, 0.0f, 0.0f};
  float topWeight = 2.0f;
};
void skinnedBar(GlbBuilder& b, const SkinnedBar& bar = {});

// The 52 ARKit blend shape names as Apple spells them (eyeBlinkLeft ...).
const std::vector<std::string>& arkitNames();
enum class ArkitSpelling { Apple, Ict, LiveLinkFace };  // eyeBlinkLeft, eyeBlink_L, EyeBlinkLeft
std::string spell(const std::string& appleName, ArkitSpelling s);

bool writeFile(const std::string& path, const std::vector<std::uint8_t>& bytes);
std::string tempDir();  // a fresh directory under the system temp dir, per test process, removed at exit

}  // namespace facsrig::test
