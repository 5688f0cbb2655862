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
  // The vertex that halves the deltas (glTF's sparse indices, hence ours,
  // increase strictly; anything else stays unsplit). Below ~20,000 deltas a
  // second thread's wake-up costs about what it saves.
  std::size_t deltas = 0;
  bool sorted = true;
  for (const auto& t : stream.targets) {
    deltas += t.vertex.size();
    sorted = sorted && std::is_sorted(t.vertex.begin(), t.vertex.end());
  }
  std::uint32_t mid = std::uint32_t(stream.positions.size());
  if (sorted && deltas >= 20000) {
    std::vector<std::uint32_t> perVertex(stream.positions.size(), 0);
    for (const auto& t : stream.targets)
      for (std::uint32_t v : t.vertex) ++perVertex[v];
    std::size_t below = 0;
    for (mid = 0; mid < perVertex.size() && 2 * below < deltas; ++mid) below += perVertex[mid];
  }
  for (const auto& t : stream.targets)
    split_.push_back(std::size_t(std::lower_bound(t.vertex.begin(), t.vertex.end(), mid) - t.vertex.begin()));
  movedSplit_ = std::size_t(std::lower_bound(moved_.begin(), moved_.end(), mid) - moved_.begin());
}

bool MorphBlender::blend(const std::vector<float>& weights, HelperThread* helper) {
  bool same = true;
  for (std::size_t t = 0; t < last_.size(); ++t) {
    const float w = t < weights.size() ? weights[t] : 0.0f;
    if (w != last_[t]) same = false;
  }
  if (same) return false;
  for (std::size_t t = 0; t < last_.size(); ++t) last_[t] = t < weights.size() ? weights[t] : 0.0f;
  restore_ = dirty_;
  dirty_ = std::any_of(last_.begin(), last_.end(), [](float w) { return w != 0.0f; });
  if (helper && splits()) {
    helper->run([this](int half) { blendHalf(half); });
  } else {
    blendHalf(0);
    blendHalf(1);
  }
  return true;
}

void MorphBlender::blendHalf(int half) {
  // Restore only the vertices morphs can move, then add the active deltas.
  const std::size_t m0 = half ? movedSplit_ : 0, m1 = half ? moved_.size() : movedSplit_;
  if (restore_)
    for (std::size_t i = m0; i < m1; ++i) {
      const std::uint32_t v = moved_[i];
      positions_[v] = stream_.positions[v];
      normals_[v] = stream_.normals[v];
    }
  for (std::size_t t = 0; t < last_.size(); ++t) {
    const float w = last_[t];
    if (w == 0.0f) continue;
    const model::MorphDelta& d = stream_.targets[t];
    const std::size_t k0 = half ? split_[t] : 0, k1 = half ? d.vertex.size() : split_[t];
    // Positions and normals in one pass: each vertex index is read once.
    if (d.normal.empty())
      for (std::size_t k = k0; k < k1; ++k) positions_[d.vertex[k]] += w * d.position[k];
    else
      for (std::size_t k = k0; k < k1; ++k) {
        const std::uint32_t v = d.vertex[k];
        positions_[v] += w * d.position[k];
        normals_[v] += w * d.normal[k];
      }
  }
}

}  // namespace facsrig::render
