// facegen's vertex order (vertex_order.hpp) on synthetic grids: the same
// triangles come out, every per-vertex array follows the renumbering, and
// llvmpipe's splitter shades fewer vertices than with a scattered numbering.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <numeric>
#include <random>
#include <set>

#include "vertex_order.hpp"

using namespace facegen;

namespace {

// An n x n grid of quads as triangles, its vertices numbered by a shuffled
// permutation (as a scan's numbering can scatter neighbours).
struct Grid {
  Layout lay;
  HeadVertices hv;
  TrianglesByMaterial tri;
};

Grid scatteredGrid(int n, unsigned seed) {
  const int side = n + 1, count = side * side;
  std::vector<std::uint32_t> number(static_cast<std::size_t>(count));
  std::iota(number.begin(), number.end(), 0u);
  std::shuffle(number.begin(), number.end(), std::mt19937(seed));
  Grid g;
  g.lay.topo.resize(std::size_t(count));
  g.lay.uv.resize(std::size_t(count));
  g.hv.position.resize(std::size_t(count));
  g.hv.normal.resize(std::size_t(count));
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x) {
      const std::uint32_t v = number[std::size_t(y * side + x)];
      g.lay.topo[v] = std::uint32_t(y * side + x);  // the "OBJ vertex"
      g.lay.uv[v] = glm::vec2(float(x), float(y)) / float(n);
      g.hv.position[v] = glm::vec3(float(x), float(y), 0.0f);
      g.hv.normal[v] = glm::normalize(glm::vec3(float(x), float(y), float(n)));  // distinct per vertex
    }
  auto& t = g.tri[0];
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const auto at = [&](int dx, int dy) { return number[std::size_t((y + dy) * side + x + dx)]; };
      t.insert(t.end(), {at(0, 0), at(1, 0), at(1, 1), at(0, 0), at(1, 1), at(0, 1)});
    }
  g.lay.triangles[0] = t;
  return g;
}

// Each triangle as its corners' positions, rotated so the smallest comes
// first (winding kept): the drawn surface, whatever the numbering and order.
std::multiset<std::array<float, 9>> surfaceOf(const std::vector<std::uint32_t>& t, const std::vector<glm::vec3>& pos) {
  std::multiset<std::array<float, 9>> s;
  for (std::size_t i = 0; i + 2 < t.size(); i += 3) {
    std::array<glm::vec3, 3> c = {pos[t[i]], pos[t[i + 1]], pos[t[i + 2]]};
    const auto less = [](glm::vec3 a, glm::vec3 b) {
      return a.x != b.x ? a.x < b.x : a.y != b.y ? a.y < b.y : a.z < b.z;
    };
    while (less(c[1], c[0]) || less(c[2], c[0])) std::rotate(c.begin(), c.begin() + 1, c.end());
    s.insert({c[0].x, c[0].y, c[0].z, c[1].x, c[1].y, c[1].z, c[2].x, c[2].y, c[2].z});
  }
  return s;
}

}  // namespace

TEST(FacegenVertexOrder, SplitterCountsRunsOfItsCache) {
  EXPECT_EQ(splitterFetches({0, 1, 2, 2, 1, 3}), 4u);      // shared corners come from the cache
  EXPECT_EQ(splitterFetches({0, 256, 1, 0, 256, 1}), 5u);  // 0 and 256 share a slot: both run again
  // The cache starts empty in each run of 1,023 indices (341 triangles).
  EXPECT_EQ(splitterFetches(std::vector<std::uint32_t>(1023, 7u)), 1u);
  EXPECT_EQ(splitterFetches(std::vector<std::uint32_t>(1024, 7u)), 2u);
  EXPECT_EQ(splitterFetches(std::vector<std::uint32_t>(2 * 1023, 7u)), 2u);
}

TEST(FacegenVertexOrder, SameTrianglesFewerShaderRuns) {
  Grid g = scatteredGrid(60, 3);  // 7,200 triangles, 3,721 vertices
  const auto before = surfaceOf(g.tri[0], g.hv.position);
  const std::size_t runsBefore = splitterFetches(g.tri[0]);
  const std::vector<std::uint32_t> remap = cacheFriendlyOrder(g.tri, g.hv.position.size());
  renumberVertices(remap, g.lay, g.hv, g.tri);
  EXPECT_EQ(surfaceOf(g.tri[0], g.hv.position), before);
  const std::size_t runsAfter = splitterFetches(g.tri[0]);
  // Scattered, a vertex runs 1.6 times (its neighbours collide in the cache);
  // ordered, about 1.25 times (a run's border vertices run in both runs).
  EXPECT_GT(runsBefore, g.hv.position.size() * 3 / 2);
  EXPECT_LT(runsAfter, g.hv.position.size() * 13 / 10) << runsBefore << " -> " << runsAfter;
}

TEST(FacegenVertexOrder, EveryPerVertexArrayFollowsTheNumbering) {
  Grid g = scatteredGrid(8, 5);
  const Grid old = g;
  const std::vector<std::uint32_t> remap = cacheFriendlyOrder(g.tri, g.hv.position.size());
  std::vector<std::uint32_t> sorted = remap;
  std::sort(sorted.begin(), sorted.end());
  for (std::uint32_t i = 0; i < sorted.size(); ++i) ASSERT_EQ(sorted[i], i) << "remap is a permutation";
  renumberVertices(remap, g.lay, g.hv, g.tri);
  for (std::size_t v = 0; v < remap.size(); ++v) {
    EXPECT_EQ(g.lay.topo[remap[v]], old.lay.topo[v]);
    EXPECT_EQ(g.lay.uv[remap[v]], old.lay.uv[v]);
    EXPECT_EQ(g.hv.position[remap[v]], old.hv.position[v]);
    EXPECT_EQ(g.hv.normal[remap[v]], old.hv.normal[v]);
  }
  // The part's triangle list keeps its order, in new numbers.
  ASSERT_EQ(g.lay.triangles[0].size(), old.lay.triangles[0].size());
  for (std::size_t i = 0; i < old.lay.triangles[0].size(); ++i)
    EXPECT_EQ(g.lay.triangles[0][i], remap[old.lay.triangles[0][i]]);
  // The first triangle drawn uses the first numbers.
  EXPECT_LT(*std::max_element(g.tri[0].begin(), g.tri[0].begin() + 3), 3u);
}

TEST(FacegenVertexOrder, UnusedVerticesKeepTheirDataLast) {
  Grid g = scatteredGrid(4, 9);
  g.tri[0].resize(6);  // two triangles of 25 vertices drawn
  const Grid old = g;
  const std::vector<std::uint32_t> remap = cacheFriendlyOrder(g.tri, g.hv.position.size());
  renumberVertices(remap, g.lay, g.hv, g.tri);
  std::set<std::uint32_t> drawn(g.tri[0].begin(), g.tri[0].end());
  EXPECT_EQ(drawn, (std::set<std::uint32_t>{0, 1, 2, 3}));
  const std::vector<std::uint32_t>& oldTri = old.tri.at(0);
  const std::set<std::uint32_t> oldDrawn(oldTri.begin(), oldTri.end());
  std::uint32_t last = 3;  // the unused follow the drawn, in their old order
  for (std::uint32_t v = 0; v < remap.size(); ++v) {
    EXPECT_EQ(g.hv.position[remap[v]], old.hv.position[v]);
    if (oldDrawn.count(v)) continue;
    EXPECT_GT(remap[v], last) << "old vertex " << v;
    last = remap[v];
  }
}
