#include "hidden_parts.hpp"

#include <meshoptimizer.h>

#include <algorithm>
#include <limits>
#include <utility>

namespace facegen {

namespace {

// Distance from p to the triangle abc (closest point by Voronoi regions, as in
// Ericson, Real-Time Collision Detection, 5.1.5).
float distanceToTriangle(glm::vec3 p, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  const glm::vec3 ab = b - a, ac = c - a, ap = p - a;
  const float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return glm::length(p - a);
  const glm::vec3 bp = p - b;
  const float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return glm::length(p - b);
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return glm::length(p - (a + ab * (d1 / (d1 - d3))));
  const glm::vec3 cp = p - c;
  const float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return glm::length(p - c);
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return glm::length(p - (a + ac * (d2 / (d2 - d6))));
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)
    return glm::length(p - (b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)))));
  const float den = 1.0f / (va + vb + vc);
  return glm::length(p - (a + ab * (vb * den) + ac * (vc * den)));
}

}  // namespace

float surfaceDeviation(const std::vector<std::uint32_t>& before, const std::vector<std::uint32_t>& after,
                       const std::vector<glm::vec3>& pos) {
  struct Box {
    glm::vec3 lo, hi;
  };
  std::vector<Box> boxes;  // each triangle's bounds: most are skipped by a box test
  for (std::size_t i = 0; i + 2 < after.size(); i += 3) {
    const glm::vec3 a = pos[after[i]], b = pos[after[i + 1]], c = pos[after[i + 2]];
    boxes.push_back({glm::min(a, glm::min(b, c)), glm::max(a, glm::max(b, c))});
  }
  std::vector<char> seen(pos.size(), 0);
  for (const std::uint32_t i : after) seen[i] = 1;  // kept vertices lie on the new surface
  if (boxes.empty()) return std::numeric_limits<float>::infinity();
  float worst = 0.0f;
  for (const std::uint32_t v : before) {
    if (seen[v]) continue;
    seen[v] = 1;
    const glm::vec3 p = pos[v];
    float best = 1e30f;
    for (std::size_t t = 0; t < boxes.size(); ++t) {
      const glm::vec3 gap = glm::max(glm::max(boxes[t].lo - p, p - boxes[t].hi), glm::vec3(0.0f));
      if (glm::dot(gap, gap) >= best * best) continue;
      const float d = distanceToTriangle(p, pos[after[3 * t]], pos[after[3 * t + 1]], pos[after[3 * t + 2]]);
      if (d >= 0.0f) best = std::min(best, d);  // a triangle with two equal corners gives NaN: skipped
    }
    worst = std::max(worst, best);
  }
  return worst;
}

SimplifiedPart simplifyPart(const std::vector<std::uint32_t>& triangles, const std::vector<glm::vec3>& pos,
                            float maxError) {
  SimplifiedPart out{triangles, 0.0f};
  if (triangles.size() < 3 || pos.empty()) return out;
  // meshoptimizer measures error relative to the extent of the vertices it is given.
  const float scale = meshopt_simplifyScale(&pos[0].x, pos.size(), sizeof(glm::vec3));
  float tolerance = maxError;
  for (int attempt = 0; attempt < 8; ++attempt, tolerance *= 0.7f) {
    std::vector<std::uint32_t> t(triangles.size());
    t.resize(meshopt_simplify(t.data(), triangles.data(), triangles.size(), &pos[0].x, pos.size(),
                              sizeof(glm::vec3), 0, tolerance / scale, meshopt_SimplifyLockBorder));
    const float d = surfaceDeviation(triangles, t, pos);
    if (d <= maxError) return {std::move(t), d};
  }
  return out;  // no tolerance kept the bound: the part as it was
}

HiddenPartsReport simplifyHiddenParts(TrianglesByMaterial& tri, const std::vector<glm::vec3>& pos,
                                      const HeadMaterials& mat, float maxError) {
  HiddenPartsReport r;
  const std::pair<int, const char*> parts[] = {
      {mat.cavity, "mouth socket"}, {mat.socket, "eye sockets"}, {mat.gums, "gums"}, {mat.tongue, "tongue"},
      {mat.teeth, "teeth"}};
  for (const auto& [m, name] : parts) {
    auto it = tri.find(m);
    if (it == tri.end()) continue;
    SimplifiedPart s = simplifyPart(it->second, pos, maxError);
    if (!r.counts.empty()) r.counts += ", ";
    r.counts += std::string(name) + " " + std::to_string(it->second.size() / 3) + " -> " +
                std::to_string(s.triangles.size() / 3);
    r.before += it->second.size() / 3;
    r.after += s.triangles.size() / 3;
    r.error = std::max(r.error, s.error);
    it->second = std::move(s.triangles);
  }
  return r;
}

}  // namespace facegen
