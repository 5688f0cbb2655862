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

// A triangle is plain when none of its vertices is in any region's mask.
std::size_t plainTrianglesFirst(const model::WrinkleMap& map, std::vector<std::uint32_t>& indices) {
  std::vector<bool> masked;
  for (const auto& r : map.regions)
    for (std::uint32_t v : r.vertex) {
      if (v >= masked.size()) masked.resize(std::size_t(v) + 1, false);
      masked[v] = true;
    }
  const auto touched = [&](std::uint32_t v) { return v < masked.size() && masked[v]; };
  std::vector<std::uint32_t> plain, wrinkled;
  const std::size_t whole = indices.size() - indices.size() % 3;  // a stray index or two stays last
  for (std::size_t t = 0; t < whole; t += 3) {
    auto& to = touched(indices[t]) || touched(indices[t + 1]) || touched(indices[t + 2]) ? wrinkled : plain;
    to.insert(to.end(), indices.begin() + std::ptrdiff_t(t), indices.begin() + std::ptrdiff_t(t + 3));
  }
  wrinkled.insert(wrinkled.end(), indices.begin() + std::ptrdiff_t(whole), indices.end());
  indices = plain;
  indices.insert(indices.end(), wrinkled.begin(), wrinkled.end());
  return plain.size();
}

}  // namespace facsrig::render
