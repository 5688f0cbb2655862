#include "vertex_order.hpp"

#include <meshoptimizer.h>

#include <array>
#include <stdexcept>

namespace facegen {

std::vector<std::uint32_t> cacheFriendlyOrder(TrianglesByMaterial& tri, std::size_t vertexCount) {
  std::vector<std::uint32_t> all;
  for (auto& [mat, t] : tri) {
    meshopt_optimizeVertexCache(t.data(), t.data(), t.size(), vertexCount);
    all.insert(all.end(), t.begin(), t.end());
  }
  std::vector<std::uint32_t> remap(vertexCount);
  std::size_t used = meshopt_optimizeVertexFetchRemap(remap.data(), all.data(), all.size(), vertexCount);
  for (auto& r : remap)
    if (r == ~0u) r = std::uint32_t(used++);  // not drawn (a hidden part's dropped vertex): keep it, last
  return remap;
}

namespace {

template <class T>
void permute(std::vector<T>& a, const std::vector<std::uint32_t>& remap) {
  if (a.size() != remap.size()) throw std::logic_error("renumberVertices: a per-vertex array of another size");
  std::vector<T> out(a.size());
  for (std::size_t v = 0; v < a.size(); ++v) out[remap[v]] = a[v];
  a.swap(out);
}

void renumber(std::vector<std::uint32_t>& indices, const std::vector<std::uint32_t>& remap) {
  for (auto& i : indices) i = remap.at(i);
}

}  // namespace

void renumberVertices(const std::vector<std::uint32_t>& remap, Layout& lay, HeadVertices& hv, TrianglesByMaterial& tri) {
  permute(lay.topo, remap);
  permute(lay.uv, remap);
  permute(hv.position, remap);
  permute(hv.normal, remap);
  for (auto& t : lay.triangles) renumber(t, remap);
  for (auto& [mat, t] : tri) renumber(t, remap);
}

std::size_t splitterFetches(const std::vector<std::uint32_t>& indices) {
  constexpr std::size_t kRun = 1023, kCache = 256;
  std::size_t fetches = 0;
  for (std::size_t start = 0; start < indices.size(); start += kRun) {
    std::array<std::uint32_t, kCache> cache;
    cache.fill(~0u);
    for (std::size_t i = start; i < indices.size() && i < start + kRun; ++i) {
      std::uint32_t& slot = cache[indices[i] % kCache];
      if (slot != indices[i]) slot = indices[i], ++fetches;
    }
  }
  return fetches;
}

}  // namespace facegen
