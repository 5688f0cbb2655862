// The hidden parts' simplification (tools/facegen/hidden_parts.*) on small synthetic meshes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "hidden_parts.hpp"

using namespace facegen;

namespace {

struct Grid {
  std::vector<glm::vec3> pos;
  std::vector<std::uint32_t> tri;
  std::set<std::uint32_t> border;
};

// An n x n quad grid over [-1, 1]² cm, lifted by `height` (metres), counter-clockwise from +z.
template <class Height>
Grid grid(int n, Height height) {
  Grid g;
  for (int y = 0; y <= n; ++y) {
    for (int x = 0; x <= n; ++x) {
      const float u = -0.01f + 0.02f * float(x) / float(n), v = -0.01f + 0.02f * float(y) / float(n);
      g.pos.emplace_back(u, v, height(u, v));
      if (x == 0 || y == 0 || x == n || y == n) g.border.insert(std::uint32_t(g.pos.size() - 1));
    }
  }
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      const std::uint32_t a = std::uint32_t(y * (n + 1) + x), b = a + 1, c = a + std::uint32_t(n) + 1, d = c + 1;
      g.tri.insert(g.tri.end(), {a, b, d, a, d, c});
    }
  }
  return g;
}

// Height of the simplified height field `tri` under (x, y): the triangle
// containing it in plan view, by barycentric weights (NaN outside all).
float heightUnder(const Grid& g, const std::vector<std::uint32_t>& tri, glm::vec2 q) {
  for (std::size_t i = 0; i + 2 < tri.size(); i += 3) {
    const glm::vec3 a = g.pos[tri[i]], b = g.pos[tri[i + 1]], c = g.pos[tri[i + 2]];
    const float den = (b.y - c.y) * (a.x - c.x) + (c.x - b.x) * (a.y - c.y);
    if (std::abs(den) < 1e-14f) continue;
    const float wa = ((b.y - c.y) * (q.x - c.x) + (c.x - b.x) * (q.y - c.y)) / den;
    const float wb = ((c.y - a.y) * (q.x - c.x) + (a.x - c.x) * (q.y - c.y)) / den;
    const float wc = 1.0f - wa - wb;
    if (wa >= -1e-5f && wb >= -1e-5f && wc >= -1e-5f) return wa * a.z + wb * b.z + wc * c.z;
  }
  return std::nanf("");
}

const auto kFlat = [](float, float) { return 0.0f; };
// A Gaussian bump in the middle of the grid, 2 mm high with a 4 mm sigma.
const auto kBump = [](float u, float v) { return 0.002f * std::exp(-(u * u + v * v) / (2 * 0.004f * 0.004f)); };

}  // namespace

TEST(FacegenHiddenParts, AFlatPartKeepsItsBorderWithFewerTriangles) {
  const Grid g = grid(16, kFlat);
  const SimplifiedPart s = simplifyPart(g.tri, g.pos, 0.1e-3f);
  ASSERT_EQ(s.triangles.size() % 3, 0u);
  EXPECT_LT(s.triangles.size(), g.tri.size() / 4);  // 512 triangles, nothing to keep inside
  const std::set<std::uint32_t> used(s.triangles.begin(), s.triangles.end());
  for (const std::uint32_t b : g.border) EXPECT_TRUE(used.count(b)) << "border vertex " << b << " dropped";
  // No triangle flipped (some along the kept border have no area), and the area
  // is the grid's: no hole, no overlap.
  float area = 0.0f;
  for (std::size_t i = 0; i < s.triangles.size(); i += 3) {
    const glm::vec3 a = g.pos[s.triangles[i]], b = g.pos[s.triangles[i + 1]], c = g.pos[s.triangles[i + 2]];
    const float z = glm::cross(b - a, c - a).z;
    EXPECT_GE(z, 0.0f) << "triangle " << i / 3;
    area += 0.5f * z;
  }
  EXPECT_NEAR(area, 4e-4f, 1e-8f);
  EXPECT_LE(s.error, 1e-6f);
}

TEST(FacegenHiddenParts, ACurvedPartStaysWithinItsBound) {
  const Grid g = grid(24, kBump);
  const SimplifiedPart loose = simplifyPart(g.tri, g.pos, 0.1e-3f);
  const SimplifiedPart tight = simplifyPart(g.tri, g.pos, 0.02e-3f);
  EXPECT_LT(loose.triangles.size(), tight.triangles.size());
  EXPECT_LT(tight.triangles.size(), g.tri.size());
  for (const auto* s : {&loose, &tight}) {
    EXPECT_LE(s->error, s == &loose ? 0.1e-3f : 0.02e-3f);
    EXPECT_EQ(s->error, surfaceDeviation(g.tri, s->triangles, g.pos));
    // Checked another way: over each input vertex the new surface's height is
    // within the bound (slopes of at most 0.3 make the vertical gap at most 5 %
    // more than the true distance).
    const float bound = s == &loose ? 0.1e-3f : 0.02e-3f;
    for (const glm::vec3 p : g.pos) {
      const float z = heightUnder(g, s->triangles, glm::vec2(p));
      ASSERT_FALSE(std::isnan(z)) << "no triangle over " << p.x << "," << p.y;
      EXPECT_LE(std::abs(z - p.z), bound * 1.05f) << "at " << p.x << "," << p.y;
    }
    for (const std::uint32_t i : s->triangles) EXPECT_LT(i, g.pos.size());
  }
}

TEST(FacegenHiddenParts, DeviationIsTheDroppedVertexsDistanceToTheSurface) {
  // A tent: four corners of a square and an apex 1 mm up; without the apex, two flat triangles.
  const std::vector<glm::vec3> pos{{0, 0, 0}, {0.01f, 0, 0}, {0.01f, 0.01f, 0}, {0, 0.01f, 0}, {0.005f, 0.005f, 0.001f},
                                   {0.02f, 0.005f, 0.0005f}};
  const std::vector<std::uint32_t> tent{0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4}, flat{0, 1, 2, 0, 2, 3};
  EXPECT_FLOAT_EQ(surfaceDeviation(tent, flat, pos), 0.001f);
  EXPECT_FLOAT_EQ(surfaceDeviation(flat, flat, pos), 0.0f);
  // Outside the triangles the distance is to the nearest edge: vertex 5 is 1 cm beyond the edge 1-2, 0.5 mm up.
  EXPECT_NEAR(surfaceDeviation({0, 1, 5}, flat, pos), std::hypot(0.01f, 0.0005f), 1e-7f);
}

TEST(FacegenHiddenParts, OnlyTheHiddenMaterialsChange) {
  const Grid g = grid(12, kFlat);
  HeadMaterials mat{};
  int next = 0;
  for (int* m : {&mat.skin, &mat.lips, &mat.head, &mat.cavity, &mat.socket, &mat.gums, &mat.tongue, &mat.teeth,
                 &mat.sclera, &mat.iris, &mat.irisR, &mat.cornea, &mat.lacrimal, &mat.blend, &mat.occlusion, &mat.lash})
    *m = next++;
  TrianglesByMaterial tri{{mat.skin, g.tri}, {mat.teeth, g.tri}, {mat.lash, g.tri}};
  const HiddenPartsReport r = simplifyHiddenParts(tri, g.pos, mat);
  EXPECT_EQ(tri[mat.skin], g.tri);
  EXPECT_EQ(tri[mat.lash], g.tri);
  EXPECT_LT(tri[mat.teeth].size(), g.tri.size());
  EXPECT_EQ(r.before, g.tri.size() / 3);
  EXPECT_EQ(r.after, tri[mat.teeth].size() / 3);
  EXPECT_EQ(r.counts, "teeth 288 -> " + std::to_string(r.after));
}
