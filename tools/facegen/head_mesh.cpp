#include "head_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace facegen {

namespace {

using nlohmann::json;

// Sparse POSITION and NORMAL deltas sharing one index list.
json morphTarget(GlbBuilder& g, const ObjMesh& m, const Layout& lay, const HeadVertices& hv, const Shape& s,
                 HeadMeshReport& report) {
  std::vector<glm::vec3> p = m.v;
  for (std::size_t i = 0; i < p.size(); ++i) p[i] += s.d[i];
  const std::vector<glm::vec3> n1 = vertexNormals(m.f, p);
  std::vector<glm::vec3> dp(p.size()), dn(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) dp[i] = s.d[i], dn[i] = n1[i] - hv.objNormals[i];
  SparseTarget st = sparseTarget(lay, dp, dn, kSparseThreshold);
  if (std::getenv("FACEGEN_VERBOSE")) {
    std::size_t c2 = 0, c5 = 0;
    for (const glm::vec3& x : s.d) c2 += glm::length(x) > 2e-3f, c5 += glm::length(x) > 5e-3f;
    std::printf("  %-18s %6zu entries; >0.02 mm %6zu; >0.05 mm %6zu\n", s.name.c_str(), st.index.size(), c2, c5);
  }
  for (glm::vec3& x : st.position) x *= kToMetres;
  report.maxDropped = std::max(report.maxDropped, st.maxDropped);
  report.sparseEntries += st.index.size();
  const std::size_t nv = lay.topo.size();
  json tj = json::object();
  if (!st.index.empty()) {
    const int iv = g.addView(st.index.data(), st.index.size() * 4);
    tj["POSITION"] = g.addSparseVec3(nv, iv, st.index.size(), st.position, true);
    bool turns = false;  // translations keep the normals: no NORMAL deltas
    for (const glm::vec3& x : st.normal) turns = turns || glm::length(x) > 1e-4f;
    if (turns) tj["NORMAL"] = g.addSparseVec3(nv, iv, st.index.size(), st.normal, false);
  } else {
    tj["POSITION"] = g.addSparseVec3(nv, st.index, st.position, true);
  }
  return tj;
}

}  // namespace

HeadVertices headVertices(const ObjMesh& m, const Layout& lay, glm::vec3 pivot) {
  HeadVertices hv;
  const std::size_t nv = lay.topo.size();
  hv.objNormals = vertexNormals(m.f, m.v);
  hv.position.resize(nv);
  hv.normal.resize(nv);
  for (std::size_t i = 0; i < nv; ++i)
    hv.position[i] = (m.v[lay.topo[i]] - pivot) * kToMetres, hv.normal[i] = hv.objNormals[lay.topo[i]];
  return hv;
}

HeadMeshReport addHeadMesh(GlbBuilder& g, const ObjMesh& m, const Layout& lay, const HeadVertices& hv,
                           const std::vector<Shape>& shapes, const TrianglesByMaterial& tri) {
  HeadMeshReport report;
  json attrs = {{"POSITION", g.addVec3(hv.position, true)},
                {"NORMAL", g.addVec3(hv.normal, false)},
                {"TEXCOORD_0", g.addVec2(lay.uv)}};
  json tjs = json::array(), tnames = json::array();
  for (const Shape& s : shapes) {
    tjs.push_back(morphTarget(g, m, lay, hv, s, report));
    tnames.push_back(s.name);
  }
  json mesh = {{"name", "head"}, {"primitives", json::array()}, {"extras", {{"targetNames", tnames}}},
               {"weights", std::vector<double>(shapes.size(), 0.0)}};
  for (const auto& [mat, t] : tri) {
    if (t.empty()) continue;
    report.triangles += t.size() / 3;
    mesh["primitives"].push_back(
        {{"attributes", attrs}, {"indices", g.addIndices(t)}, {"material", mat}, {"mode", 4}, {"targets", tjs}});
  }
  report.primitives = mesh["primitives"].size();
  g.doc()["meshes"] = json::array({mesh});
  return report;
}

void addHeadNodes(GlbBuilder& g, const ObjMesh& m, const FaceFrame& fr, glm::vec3 pivot) {
  json& j = g.doc();
  j["nodes"] = json::array({{{"name", "head"}, {"mesh", 0},
                             {"translation", {pivot.x * kToMetres, pivot.y * kToMetres, pivot.z * kToMetres}}}});
  // The camera's framing box (src/model: Model::framingBounds): head and neck, the face
  // (nose tip) in the middle.
  float top = -1e9f, xMax = 0.0f;
  for (const glm::vec3& p : m.v) top = std::max(top, p.y), xMax = std::max(xMax, std::abs(p.x));
  const glm::vec3 c(0.0f, fr.lm[30].y, fr.lm[30].z - 6.0f);
  const glm::vec3 half(xMax * 0.92f, top - c.y + 0.4f, 10.0f);
  j["nodes"].push_back({{"name", "frame"},
                        {"translation", {c.x * kToMetres, c.y * kToMetres, c.z * kToMetres}},
                        {"scale", {half.x * kToMetres, half.y * kToMetres, half.z * kToMetres}}});
  j["scenes"] = json::array({{{"name", "facsrig default head"}, {"nodes", {0, 1}}}});
  j["scene"] = 0;
  j["asset"]["copyright"] = "ICT-FaceKit (c) 2020 USC Institute for Creative Technologies, MIT licence; see NOTICE";
}

}  // namespace facegen
