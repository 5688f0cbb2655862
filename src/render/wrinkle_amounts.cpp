#include "render/wrinkle_amounts.hpp"

#include <algorithm>

namespace facsrig::render {

WrinkleAmounts::WrinkleAmounts(const model::WrinkleMap& map, std::size_t vertexCount)
    : map_(map), amounts_(vertexCount, 0.0f), drive_(map.regions.size(), 0.0f) {
  std::uint32_t lo = ~0u, hi = 0;
  for (const auto& r : map.regions)
    for (std::uint32_t v : r.vertex)
      if (v < vertexCount) lo = std::min(lo, v), hi = std::max(hi, v + 1);
  if (hi > lo) first_ = lo, end_ = hi;
}

bool WrinkleAmounts::update(const std::vector<float>& weights) {
  bool same = true;
  for (std::size_t r = 0; r < map_.regions.size(); ++r) {
    float d = 0.0f;
    for (const model::WrinkleDrive& k : map_.regions[r].drives)
      d += k.gain * (k.target < weights.size() ? weights[k.target] : 0.0f);
    d = std::clamp(d, 0.0f, 1.0f);  // a region at full depth stays there
    if (d != drive_[r]) same = false;
    drive_[r] = d;
  }
  if (same) return false;
  std::fill(amounts_.begin() + first_, amounts_.begin() + end_, 0.0f);
  active_ = false;
  for (std::size_t r = 0; r < map_.regions.size(); ++r) {
    if (drive_[r] == 0.0f) continue;
    const model::WrinkleRegion& reg = map_.regions[r];
    for (std::size_t k = 0; k < reg.vertex.size(); ++k)
      if (reg.vertex[k] < amounts_.size()) amounts_[reg.vertex[k]] += reg.weight[k] * drive_[r];
    active_ = true;
  }
  for (std::uint32_t v = first_; v < end_; ++v) amounts_[v] = std::min(amounts_[v], 1.0f);
  return true;
}

}  // namespace facsrig::render
