#include "render/morph_blender.hpp"

#include <algorithm>

namespace facsrig::render {

MorphBlender::MorphBlender(const model::VertexStream& stream)
    : stream_(stream), positions_(stream.positions), normals_(stream.normals) {
  std::vector<bool> moved(stream.positions.size(), false);
  for (const auto& t : stream.targets)
    for (std::uint32_t v : t.vertex) moved[v] = true;
  for (std::uint32_t v = 0; v < moved.size(); ++v)
    if (moved[v]) moved_.push_back(v);
  if (!moved_.empty()) {
    first_ = moved_.front();
    end_ = moved_.back() + 1;
  }
  last_.assign(stream.targets.size(), 0.0f);
}

bool MorphBlender::blend(const std::vector<float>& weights) {
  bool same = true;
  for (std::size_t t = 0; t < last_.size(); ++t) {
    const float w = t < weights.size() ? weights[t] : 0.0f;
    if (w != last_[t]) same = false;
  }
  if (same) return false;
  for (std::size_t t = 0; t < last_.size(); ++t) last_[t] = t < weights.size() ? weights[t] : 0.0f;
  // Restore only the vertices morphs can move, then add the active deltas.
  if (dirty_)
    for (std::uint32_t v : moved_) {
      positions_[v] = stream_.positions[v];
      normals_[v] = stream_.normals[v];
    }
  dirty_ = false;
  for (std::size_t t = 0; t < last_.size(); ++t) {
    const float w = last_[t];
    if (w == 0.0f) continue;
    dirty_ = true;
    const model::MorphDelta& d = stream_.targets[t];
    const std::size_t n = d.vertex.size();
    // Positions and normals in one pass: each vertex index is read once.
    if (d.normal.empty())
      for (std::size_t k = 0; k < n; ++k) positions_[d.vertex[k]] += w * d.position[k];
    else
      for (std::size_t k = 0; k < n; ++k) {
        const std::uint32_t v = d.vertex[k];
        positions_[v] += w * d.position[k];
        normals_[v] += w * d.normal[k];
      }
  }
  return true;
}

}  // namespace facsrig::render
