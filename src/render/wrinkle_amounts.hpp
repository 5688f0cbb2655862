// Per-vertex wrinkle amounts of a mesh's wrinkle map (model::WrinkleMap):
// amount(v) = min(1, sum over regions of mask(v) x clamp(sum of gain x target weight, 0, 1)).
// Worked out on the CPU where the morphs are blended, so the skin shader
// reads one interpolated float and takes one texture tap - and none while
// every amount is zero. Left and right regions fade with their own side.
#pragma once

#include <cstdint>
#include <vector>

#include "model/model.hpp"

namespace facsrig::render {

class WrinkleAmounts {
 public:
  WrinkleAmounts(const model::WrinkleMap& map, std::size_t vertexCount);

  // Recomputes for `weights` (one per target; missing entries count as 0).
  // Returns true when the amounts changed since the last call.
  bool update(const std::vector<float>& weights);

  const std::vector<float>& amounts() const { return amounts_; }
  bool active() const { return active_; }  // some vertex has an amount above 0
  // The vertex range any mask covers, for partial uploads.
  std::uint32_t firstMasked() const { return first_; }
  std::uint32_t endMasked() const { return end_; }

 private:
  const model::WrinkleMap& map_;
  std::vector<float> amounts_, drive_;  // drive_: each region's clamped target sum, last call
  std::uint32_t first_ = 0, end_ = 0;
  bool active_ = false;
};

// Reorders a triangle list so the triangles no region's mask touches come
// first, each group in its old order; returns how many indices the first
// group takes. Those triangles have an amount of 0 at every vertex, so the
// renderer draws them without the wrinkle map's tap.
std::size_t plainTrianglesFirst(const model::WrinkleMap& map, std::vector<std::uint32_t>& indices);

}  // namespace facsrig::render
