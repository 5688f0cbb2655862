// CPU morph blending of one vertex stream: base + sum of weight x sparse
// delta, positions and normals. Only targets with a non-zero weight cost
// anything, and nothing is recomputed while the weights stay the same. With
// a helper thread, two halves of the vertices are blended at once.
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

#include "model/model.hpp"
#include "render/helper_thread.hpp"

namespace facsrig::render {

class MorphBlender {
 public:
  explicit MorphBlender(const model::VertexStream& stream);

  // Blends for `weights` (one per target; missing entries count as 0).
  // Returns true when positions/normals changed since the last call. With
  // `helper`, a large stream's vertices are split into two halves of about
  // equal work, blended at once; the result is the same to the bit (each
  // vertex still adds its targets in order).
  bool blend(const std::vector<float>& weights, HelperThread* helper = nullptr);

  const std::vector<glm::vec3>& positions() const { return positions_; }
  const std::vector<glm::vec3>& normals() const { return normals_; }
  // Whether blend() shares the work with a helper it is given (a large
  // stream whose target indices increase).
  bool splits() const { return movedSplit_ < moved_.size(); }
  // The vertex range touched by any morph target, for partial uploads.
  std::uint32_t firstMoved() const { return first_; }
  std::uint32_t endMoved() const { return end_; }

 private:
  const model::VertexStream& stream_;
  std::vector<glm::vec3> positions_, normals_;
  std::vector<float> last_;
  std::vector<std::uint32_t> moved_;  // union of every target's vertices
  std::uint32_t first_ = 0, end_ = 0;
  bool dirty_ = false;  // current arrays differ from the base
  // The split: half 0 is the vertices below the one that halves the deltas
  // (all of them when the stream is too small to be worth a second thread);
  // per target, its first delta of half 1, and the same in moved_.
  std::vector<std::size_t> split_;
  std::size_t movedSplit_ = 0;
  bool restore_ = false;  // this blend first restores the moved vertices

  void blendHalf(int half);
};

}  // namespace facsrig::render
