// CPU skinning of one vertex stream by a glTF skin: each vertex moves with
// up to four joints, by the weighted sum of (joint's world matrix x its
// inverse bind matrix). It runs after morph blending, on the blended
// vertices, and writes world space (the skinned node's own transform is not
// applied, as glTF says). Nothing is recomputed while the joints and the
// blended vertices stay the same.
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "model/model.hpp"

namespace facsrig::render {

class Skinner {
 public:
  Skinner(const model::VertexStream& stream, const model::Skin& skin);

  // Skins `positions`/`normals` (one per stream vertex) with the joints of
  // `world` (every node's world matrix). `inputChanged`: they differ from the
  // last call. Returns true when the skinned vertices changed.
  bool skin(const std::vector<glm::vec3>& positions, const std::vector<glm::vec3>& normals,
            const std::vector<glm::mat4>& world, bool inputChanged);

  const std::vector<glm::vec3>& positions() const { return positions_; }
  const std::vector<glm::vec3>& normals() const { return normals_; }

 private:
  const model::VertexStream& stream_;
  const model::Skin& skin_;
  std::vector<glm::mat4> joint_;   // the joint matrices last skinned with
  std::vector<glm::mat3> normal_;  // their inverse transposes, for normals under any scale
  std::vector<glm::vec3> positions_, normals_;
  bool done_ = false;  // skinned at least once
};

}  // namespace facsrig::render
