#include "render/skinner.hpp"

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/geometric.hpp>

namespace facsrig::render {

Skinner::Skinner(const model::VertexStream& stream, const model::Skin& skin)
    : stream_(stream), skin_(skin), positions_(stream.positions), normals_(stream.normals) {}

bool Skinner::skin(const std::vector<glm::vec3>& positions, const std::vector<glm::vec3>& normals,
                   const std::vector<glm::mat4>& world, bool inputChanged) {
  std::vector<glm::mat4> joints = model::jointMatrices(skin_, world);
  if (done_ && !inputChanged && joints == joint_) return false;
  done_ = true;
  joint_ = std::move(joints);
  normal_.resize(joint_.size());
  for (std::size_t j = 0; j < joint_.size(); ++j) normal_[j] = glm::inverseTranspose(glm::mat3(joint_[j]));
  for (std::size_t v = 0; v < positions_.size(); ++v) {
    const glm::u16vec4 j = stream_.joints[v];
    const glm::vec4 w = stream_.weights[v];
    positions_[v] = glm::vec3(model::blendJoints(joint_, j, w) * glm::vec4(positions[v], 1.0f));
    glm::mat3 n(0.0f);
    for (int k = 0; k < 4; ++k)
      if (w[k] > 0.0f && j[k] < normal_.size()) n += w[k] * normal_[j[k]];
    const glm::vec3 nn = n * normals[v];
    const float len = glm::length(nn);
    normals_[v] = len > 0.0f ? nn / len : normals[v];
  }
  return true;
}

}  // namespace facsrig::render
