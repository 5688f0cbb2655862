// CPU skinning of one vertex stream by a glTF skin: each vertex moves with
// up to four joints, by the weighted sum of its joints' matrices (world x
// inverse bind; model::jointMatrices). It runs after morph blending, on the
// blended vertices, and writes world space (the skinned node's own
// transform is not applied, as glTF says). The renderer works out the
// joint matrices once per skin and calls it when they or the blend moved.
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <vector>

#include "model/model.hpp"
#include "render/helper_thread.hpp"

namespace facsrig::render {

class Skinner {
 public:
  explicit Skinner(const model::VertexStream& stream);

  // Skins `positions`/`normals` (one per stream vertex) and the stream's
  // tangents by `joints`; normals by their inverse transposes
  // `jointNormals`, which stay perpendicular to the surface under any scale.
  // With `helper`, the two halves of the vertices are skinned at once.
  void skin(const std::vector<glm::vec3>& positions, const std::vector<glm::vec3>& normals,
            const std::vector<glm::mat4>& joints, const std::vector<glm::mat3>& jointNormals,
            HelperThread* helper = nullptr);

  const std::vector<glm::vec3>& positions() const { return positions_; }
  const std::vector<glm::vec3>& normals() const { return normals_; }
  const std::vector<glm::vec4>& tangents() const { return tangents_; }  // empty when the stream has none
  const model::VertexStream& stream() const { return stream_; }

 private:
  const model::VertexStream& stream_;
  std::vector<glm::vec3> positions_, normals_;
  std::vector<glm::vec4> tangents_;

  void skinRange(std::size_t first, std::size_t end, const std::vector<glm::vec3>& positions,
                 const std::vector<glm::vec3>& normals, const std::vector<glm::mat4>& joints,
                 const std::vector<glm::mat3>& jointNormals);
};

}  // namespace facsrig::render
