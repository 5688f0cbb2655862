#include "head_materials.hpp"

#include <algorithm>
#include <cstdio>

namespace facegen {

namespace {

using nlohmann::json;

// Lash tips: per strip, 0 at the vertex nearest the eye centre, 1 at the farthest.
std::vector<float> lashTips(const FaceInput& in, const FaceFrame& fr, const std::vector<std::size_t>& lashFaces) {
  const ObjMesh& m = in.mesh;
  std::vector<float> tip(m.v.size(), 0.0f);
  const std::vector<int> comp = faceComponents(m, lashFaces);
  const int nc = comp.empty() ? 0 : *std::max_element(comp.begin(), comp.end()) + 1;
  std::vector<float> lo(std::size_t(nc), 1e9f), hi(std::size_t(nc), -1e9f);
  auto dist = [&](int v) {
    const glm::vec3 p = m.v[std::size_t(v)];
    return glm::length(p - fr.eyeCentre[p.x >= 0 ? 0 : 1]);
  };
  for (std::size_t k = 0; k < lashFaces.size(); ++k)
    for (int c = 0; c < m.f[lashFaces[k]].n; ++c) {
      const float d = dist(m.f[lashFaces[k]].v[std::size_t(c)]);
      lo[std::size_t(comp[k])] = std::min(lo[std::size_t(comp[k])], d);
      hi[std::size_t(comp[k])] = std::max(hi[std::size_t(comp[k])], d);
    }
  for (std::size_t k = 0; k < lashFaces.size(); ++k)
    for (int c = 0; c < m.f[lashFaces[k]].n; ++c) {
      const int v = m.f[lashFaces[k]].v[std::size_t(c)];
      const std::size_t ci = std::size_t(comp[k]);
      tip[std::size_t(v)] = (dist(v) - lo[ci]) / std::max(hi[ci] - lo[ci], 1e-6f);
    }
  std::printf("facegen: %d eyelash strips\n", nc);
  return tip;
}

json material(const std::string& name, glm::vec4 base, float rough, int tex = -1) {
  json m = {{"name", name},
            {"pbrMetallicRoughness",
             {{"baseColorFactor", {base.r, base.g, base.b, base.a}}, {"metallicFactor", 0.0}, {"roughnessFactor", rough}}}};
  if (tex >= 0) m["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", tex}};
  return m;
}

json blended(json m) {
  m["alphaMode"] = "BLEND";
  return m;
}

}  // namespace

HeadTextures bakeHeadTextures(GlbBuilder& g, const FaceInput& in, const FaceFrame& fr,
                              const std::vector<glm::vec3>& n0) {
  json& j = g.doc();
  j["samplers"] = json::array({{{"magFilter", 9729}, {"minFilter", 9987}, {"wrapS", 10497}, {"wrapT", 33071}}});
  j["textures"] = json::array();
  HeadTextures out{};
  auto texture = [&](const Image& img) {
    const std::vector<std::uint8_t> png = encodePng(img);
    out.bytes += png.size();
    const int im = g.addPng(png);
    j["textures"].push_back({{"sampler", 0}, {"source", im}});
    return int(j["textures"].size()) - 1;
  };
  const ObjMesh& m = in.mesh;
  const auto& pf = in.partFaces;
  auto skin = [&](const Texel& t) { return skinColour(fr, t); };
  out.face = texture(bake(m, n0, pf[kFace], 0, 1024, 3, true, skin));
  out.head = texture(bake(m, n0, pf[kHeadNeck], 1, 512, 3, true, skin));
  out.sclera = texture(bake(m, n0, pf[kScleraL], 0, 512, 3, true, [&](const Texel& t) { return scleraColour(fr, t); }));
  // One iris texture per eye: the two irises' uv layouts are not mirror images.
  out.iris = texture(bake(m, n0, pf[kIrisL], 0, 512, 3, true, [&](const Texel& t) { return irisColour(fr, t); }));
  out.irisR = texture(bake(m, n0, pf[kIrisR], 0, 512, 3, true, [&](const Texel& t) { return irisColour(fr, t); }));
  out.occlusion =
      texture(bake(m, n0, pf[kOcclusionL], 0, 128, 4, true, [&](const Texel& t) { return occlusionColour(fr, t); }));
  std::vector<std::size_t> lashFaces = pf[kLashesL];
  lashFaces.insert(lashFaces.end(), pf[kLashesR].begin(), pf[kLashesR].end());
  const std::vector<float> tip = lashTips(in, fr, lashFaces);
  out.lash = texture(bake(m, n0, lashFaces, 6, 1024, 4, true, [&](const Texel& t) { return lashColour(t); }, &tip));
  return out;
}

HeadMaterials addHeadMaterials(GlbBuilder& g, const HeadTextures& t) {
  json& j = g.doc();
  j["materials"] = json::array();
  auto add = [&](json mat) {
    j["materials"].push_back(mat);
    return int(j["materials"].size()) - 1;
  };
  const glm::vec4 skinTone(0.41f, 0.348f, 0.245f, 1.0f);  // Monk 4 (#eadaba) linear x 0.5 (src/render/appearance.cpp)
  HeadMaterials m{};
  m.skin = add(material("skin", skinTone, 0.5f, t.face));
  m.lips = add(material("lips", skinTone, 0.38f, t.face));
  m.head = add(material("skin_head", skinTone, 0.55f, t.head));
  m.cavity = add(material("mouth_cavity", {0.20f, 0.05f, 0.05f, 1}, 0.5f));
  m.socket = add(material("eye_socket", {0.55f, 0.25f, 0.22f, 1}, 0.35f));
  m.gums = add(material("gums", {0.42f, 0.13f, 0.13f, 1}, 0.35f));
  m.tongue = add(material("tongue", {0.36f, 0.11f, 0.11f, 1}, 0.45f));
  m.teeth = add(material("teeth", {0.85f, 0.82f, 0.72f, 1}, 0.3f));
  m.sclera = add(material("sclera", {1, 1, 1, 1}, 0.12f, t.sclera));
  m.iris = add(material("iris", {0.147f, 0.067f, 0.027f, 1}, 0.1f, t.iris));  // brown
  m.irisR = add(material("iris", {0.147f, 0.067f, 0.027f, 1}, 0.1f, t.irisR));
  m.cornea = add(blended(material("cornea", {1, 1, 1, 0.04f}, 0.03f)));
  m.lacrimal = add(blended(material("lacrimal_fluid", {0.55f, 0.35f, 0.33f, 0.12f}, 0.05f)));
  m.blend = add(blended(material("eye_blend", {0.45f, 0.22f, 0.2f, 0.25f}, 0.4f)));
  m.occlusion = add(blended(material("eye_occlusion", {1, 1, 1, 1}, 1.0f, t.occlusion)));
  json lash = blended(material("eyelashes", {1, 1, 1, 1}, 0.7f, t.lash));
  lash["doubleSided"] = true;
  m.lash = add(lash);
  return m;
}

}  // namespace facegen
