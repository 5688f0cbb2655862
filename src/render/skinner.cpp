#include "render/skinner.hpp"

#include <glm/geometric.hpp>

namespace facsrig::render {

Skinner::Skinner(const model::VertexStream& stream)
    : stream_(stream), positions_(stream.positions), normals_(stream.normals), tangents_(stream.tangents) {}

void Skinner::skin(const std::vector<glm::vec3>& positions, const std::vector<glm::vec3>& normals,
                   const std::vector<glm::mat4>& joints, const std::vector<glm::mat3>& jointNormals,
                   HelperThread* helper) {
  const std::size_t n = positions_.size(), mid = n / 2;
  // A few thousand vertices take less than waking the helper.
  if (!helper || n < 4096) return skinRange(0, n, positions, normals, joints, jointNormals);
  helper->run([&](int half) {
    skinRange(half ? mid : 0, half ? n : mid, positions, normals, joints, jointNormals);
  });
}

void Skinner::skinRange(std::size_t first, std::size_t end, const std::vector<glm::vec3>& positions,
                        const std::vector<glm::vec3>& normals, const std::vector<glm::mat4>& joints,
                        const std::vector<glm::mat3>& jointNormals) {
  const bool tangents = !tangents_.empty();
  for (std::size_t v = first; v < end; ++v) {
    const glm::u16vec4 j = stream_.joints[v];
    const glm::vec4 w = stream_.weights[v];
    const glm::mat4 m = model::blendJoints(joints, j, w);
    positions_[v] = glm::vec3(m * glm::vec4(positions[v], 1.0f));
    // The normals' blend, written out: through a shared function (as
    // blendJoints is for positions) the skinning ran at half the speed.
    glm::mat3 n(0.0f);
    for (int k = 0; k < 4; ++k)
      if (w[k] > 0.0f && j[k] < jointNormals.size()) n += w[k] * jointNormals[j[k]];
    const glm::vec3 nn = n * normals[v];
    const float len = glm::length(nn);
    normals_[v] = len > 0.0f ? nn / len : normals[v];
    if (tangents) {
      const glm::vec4 t = stream_.tangents[v];
      const glm::vec3 tt = glm::mat3(m) * glm::vec3(t);  // along the surface: the matrix itself
      const float tl = glm::length(tt);
      tangents_[v] = glm::vec4(tl > 0.0f ? tt / tl : glm::vec3(t), t.w);
    }
  }
}

}  // namespace facsrig::render
