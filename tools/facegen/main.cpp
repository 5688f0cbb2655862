// facegen: builds assets/face/ (face.glb, profile.json, identity.bin, NOTICE)
// from an extracted ICT-FaceKit FaceXModel/ folder.
// Usage: facegen <FaceXModel dir> <output dir>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include "bake.hpp"
#include "glb.hpp"
#include "ict.hpp"
#include "obj.hpp"
#include "profile.hpp"
#include "targets.hpp"

using namespace facegen;
using nlohmann::json;

namespace {

constexpr float kToMetres = 0.01f;         // ICT is in centimetres
constexpr float kSparseThreshold = 1e-3f;  // cm: deltas of 0.01 mm or less are dropped
constexpr float kIdentityMaxError = 5e-5f; // m: 0.05 mm

void writeFile(const std::string& path, const void* data, std::size_t n) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error(path + ": cannot write");
  out.write(static_cast<const char*>(data), std::streamsize(n));
  if (!out) throw std::runtime_error(path + ": write failed");
}

json material(const std::string& name, glm::vec4 base, float rough, int tex = -1) {
  json m = {{"name", name},
            {"pbrMetallicRoughness",
             {{"baseColorFactor", {base.r, base.g, base.b, base.a}}, {"metallicFactor", 0.0}, {"roughnessFactor", rough}}}};
  if (tex >= 0) m["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", tex}};
  return m;
}

struct Shape {
  std::string name;
  std::vector<glm::vec3> d;  // cm, per OBJ vertex
};

void put32(std::vector<std::uint8_t>& b, std::uint32_t x) {
  for (int i = 0; i < 4; ++i) b.push_back(std::uint8_t((x >> (8 * i)) & 0xff));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s <FaceXModel dir> <output dir>\n", argv[0]);
    return 2;
  }
  try {
    const std::string dir = argv[1], outDir = argv[2];
    const std::string neutralFile = dir + "/generic_neutral_mesh.obj";
    ObjMesh m = parseObj(readTextFile(neutralFile), neutralFile);
    if (m.v.size() != kIctVertices)
      throw InputError(neutralFile + ": " + std::to_string(m.v.size()) + " vertices, expected ICT's " +
                       std::to_string(kIctVertices));
    const std::vector<Part> parts = ictFaceParts(m.f.size(), neutralFile);
    std::vector<std::vector<std::size_t>> partFaces(kPartCount);
    for (std::size_t f = 0; f < parts.size(); ++f) partFaces[std::size_t(parts[f])].push_back(f);

    // Shape names: vertex_indices.json's expressions, ICT's cheekRaiser extras, the pupils.
    const std::string indexFile = dir + "/vertex_indices.json";
    json index;
    try {
      index = json::parse(readTextFile(indexFile));
    } catch (const json::exception& e) {
      throw InputError(indexFile + ": " + e.what());
    }
    if (!index.contains("expressions") || !index["expressions"].is_array())
      throw InputError(indexFile + ": /expressions: missing or not an array");
    std::vector<std::string> names;
    for (std::size_t i = 0; i < index["expressions"].size(); ++i) {
      const json& n = index["expressions"][i];
      if (!n.is_string()) throw InputError(indexFile + ": /expressions/" + std::to_string(i) + ": not a string");
      names.push_back(n.get<std::string>());
    }
    for (const char* extra : {"cheekRaiser_L", "cheekRaiser_R", kPupilShapes[0], kPupilShapes[1]}) names.push_back(extra);

    std::vector<Shape> shapes;
    for (const std::string& n : names) {
      const std::string f = dir + "/" + n + ".obj";
      std::vector<glm::vec3> p = parseObjPositions(readTextFile(f), f, m.v.size());
      Shape s{n, std::vector<glm::vec3>(p.size())};
      for (std::size_t i = 0; i < p.size(); ++i) s.d[i] = p[i] - m.v[i];
      shapes.push_back(std::move(s));
    }
    std::vector<std::vector<glm::vec3>> identity;
    for (int k = 0; k < kIdentityModes; ++k) {
      char n[32];
      std::snprintf(n, sizeof n, "identity%03d.obj", k);
      const std::string f = dir + "/" + n;
      std::vector<glm::vec3> p = parseObjPositions(readTextFile(f), f, m.v.size());
      for (std::size_t i = 0; i < p.size(); ++i) p[i] = (p[i] - m.v[i]) * kToMetres;
      identity.push_back(std::move(p));
    }

    // The face frame for textures and generated targets.
    FaceFrame fr;
    for (int i = 0; i < 68; ++i) fr.lm[std::size_t(i)] = m.v[std::size_t(kLandmarks[std::size_t(i)])];
    auto partVertices = [&](Part p) {
      std::vector<bool> used(m.v.size(), false);
      for (std::size_t f : partFaces[std::size_t(p)])
        for (int k = 0; k < m.f[f].n; ++k) used[std::size_t(m.f[f].v[std::size_t(k)])] = true;
      std::vector<std::size_t> out;
      for (std::size_t i = 0; i < used.size(); ++i)
        if (used[i]) out.push_back(i);
      return out;
    };
    for (int e = 0; e < 2; ++e) {
      const auto sclera = partVertices(e == 0 ? kScleraL : kScleraR);
      const auto iris = partVertices(e == 0 ? kIrisL : kIrisR);
      glm::vec3 lo(1e9f), hi(-1e9f);
      for (std::size_t v : sclera) lo = glm::min(lo, m.v[v]), hi = glm::max(hi, m.v[v]);
      glm::vec3 c = (lo + hi) * 0.5f;
      float r = 0.0f;
      for (std::size_t v : sclera) r += glm::length(m.v[v] - c);
      r /= float(sclera.size());
      // The gaze: toward the iris's most forward point.
      glm::vec3 front = c;
      for (std::size_t v : iris)
        if (m.v[v].z > front.z) front = m.v[v];
      const glm::vec3 axis = glm::normalize(front - c);
      float ir = 0.0f;
      for (std::size_t v : iris) {
        const glm::vec3 q = m.v[v] - c;
        if (glm::dot(q, axis) > 0.5f * r) ir = std::max(ir, glm::length(q - glm::dot(q, axis) * axis));
      }
      fr.eyeCentre[e] = c;
      fr.eyeAxis[e] = axis;
      fr.eyeRadius[e] = r;
      // ICT's iris mesh reaches well past the limbus; paint the iris at a human
      // proportion (11.7 mm of a 24 mm eyeball ~ 0.4 of its radius).
      fr.irisRadius[e] = std::min(ir, 0.4f * r);
    }

    // Generated targets: head pose about the upper neck, nostril wings.
    float yMin = 1e9f;
    for (const glm::vec3& p : m.v) yMin = std::min(yMin, p.y);
    const glm::vec3 ear = (fr.lm[0] + fr.lm[16]) * 0.5f;
    const glm::vec3 pivot(0.0f, ear.y - 2.5f, ear.z - 1.0f);
    const float yLow = yMin + 1.5f, yHigh = fr.lm[8].y - 0.5f;
    // Head pose: node "head" (at the pivot) turns rigidly; neck* targets turn the neck back.
    struct Pose { const char* name; glm::vec3 axis; float deg; glm::vec3 offset; };
    const Pose poses[] = {{"neckTurnLeft", {0, 1, 0}, 30, {}}, {"neckTurnRight", {0, 1, 0}, -30, {}},
                          {"neckUp", {1, 0, 0}, -20, {}},      {"neckDown", {1, 0, 0}, 20, {}},
                          {"neckTiltLeft", {0, 0, -1}, 20, {}}, {"neckTiltRight", {0, 0, 1}, 20, {}},
                          {"neckForward", {}, 0, {0, 0, 2}},    {"neckBack", {}, 0, {0, 0, -2}}};
    for (const Pose& q : poses)
      shapes.push_back({q.name, q.deg != 0 ? neckCounterRotation(m.v, pivot, q.axis, q.deg, yLow, yHigh)
                                           : neckCounterTranslation(m.v, q.offset, yLow, yHigh)});
    {
      // Eye rotation: ICT's eyeLook shapes move the lids but not the eyeballs, so the
      // eyeballs (sclera, cornea, iris) turn about their centres in targets of their own.
      std::vector<int> eyeOf(m.v.size(), -1);
      for (Part p : {kScleraL, kIrisL})
        for (std::size_t v : partVertices(p)) eyeOf[v] = 0;
      for (Part p : {kScleraR, kIrisR})
        for (std::size_t v : partVertices(p)) eyeOf[v] = 1;
      struct Turn { const char* name; glm::vec3 axis; float deg; };
      for (const Turn& t : {Turn{"eyesTurnLeft", {0, 1, 0}, 25}, Turn{"eyesTurnRight", {0, 1, 0}, -25},
                            Turn{"eyesUp", {1, 0, 0}, -20}, Turn{"eyesDown", {1, 0, 0}, 20}}) {
        std::vector<glm::vec3> d(m.v.size(), glm::vec3(0.0f));
        const glm::quat q = glm::angleAxis(glm::radians(t.deg), t.axis);
        for (std::size_t v = 0; v < m.v.size(); ++v)
          if (eyeOf[v] >= 0) {
            const glm::vec3 c = fr.eyeCentre[eyeOf[v]];
            d[v] = c + q * (m.v[v] - c) - m.v[v];
          }
        shapes.push_back({t.name, d});
      }
    }
    {
      std::vector<bool> skin(m.v.size(), false);
      for (std::size_t v : partVertices(kFace)) skin[v] = true;
      // Landmarks 31 and 35 are the nostril wings' lower ends; the wing sits a little above and out.
      const glm::vec3 alaA = fr.lm[31] + glm::vec3(fr.lm[31].x > 0 ? 0.25f : -0.25f, 0.25f, -0.2f);
      const glm::vec3 alaB = fr.lm[35] + glm::vec3(fr.lm[35].x > 0 ? 0.25f : -0.25f, 0.25f, -0.2f);
      const glm::vec3 alaL = alaA.x > 0 ? alaA : alaB, alaR = alaA.x > 0 ? alaB : alaA;
      shapes.push_back({"nostrilDilate_L", nostrilWing(m.v, skin, alaL, 0.45f, 0.15f, 1.2f)});
      shapes.push_back({"nostrilDilate_R", nostrilWing(m.v, skin, alaR, 0.45f, 0.15f, 1.2f)});
      std::vector<glm::vec3> both = nostrilWing(m.v, skin, alaL, 0.45f, -0.1f, 1.2f);
      const std::vector<glm::vec3> r = nostrilWing(m.v, skin, alaR, 0.45f, -0.1f, 1.2f);
      for (std::size_t i = 0; i < both.size(); ++i) both[i] += r[i];
      shapes.push_back({"nostrilCompress", both});
    }
    // Which side ICT calls _L: report it (facsrig's L is the character's left, +x).
    for (const Shape& s : shapes)
      if (s.name == "eyeBlink_L") {
        double sx = 0, n = 0;
        for (std::size_t i = 0; i < s.d.size(); ++i)
          if (glm::length(s.d[i]) > 0.05f) sx += m.v[i].x, ++n;
        std::printf("facegen: eyeBlink_L moves vertices at mean x = %.2f cm\n", n > 0 ? sx / n : 0.0);
      }

    // Render layout and normals.
    const Layout lay = buildLayout(m, parts);
    const std::size_t nv = lay.topo.size();
    const std::vector<glm::vec3> n0 = vertexNormals(m.f, m.v);
    std::vector<glm::vec3> pos(nv), nrm(nv);
    for (std::size_t i = 0; i < nv; ++i) pos[i] = (m.v[lay.topo[i]] - pivot) * kToMetres, nrm[i] = n0[lay.topo[i]];

    // Textures.
    GlbBuilder g;
    json& j = g.doc();
    j["samplers"] = json::array({{{"magFilter", 9729}, {"minFilter", 9987}, {"wrapS", 10497}, {"wrapT", 33071}}});
    j["textures"] = json::array();
    std::size_t textureBytes = 0;
    auto texture = [&](const Image& img) {
      const std::vector<std::uint8_t> png = encodePng(img);
      textureBytes += png.size();
      const int im = g.addPng(png);
      j["textures"].push_back({{"sampler", 0}, {"source", im}});
      return int(j["textures"].size()) - 1;
    };
    auto skin = [&](const Texel& t) { return skinColour(fr, t); };
    const int faceTex = texture(bake(m, n0, partFaces[kFace], 0, 1024, 3, true, skin));
    const int headTex = texture(bake(m, n0, partFaces[kHeadNeck], 1, 512, 3, true, skin));
    const int scleraTex = texture(bake(m, n0, partFaces[kScleraL], 0, 512, 3, true, [&](const Texel& t) { return scleraColour(fr, t); }));
    // One iris texture per eye: the two irises' uv layouts are not mirror images.
    const int irisTex = texture(bake(m, n0, partFaces[kIrisL], 0, 512, 3, true, [&](const Texel& t) { return irisColour(fr, t); }));
    const int irisTexR = texture(bake(m, n0, partFaces[kIrisR], 0, 512, 3, true, [&](const Texel& t) { return irisColour(fr, t); }));
    const int occlTex = texture(bake(m, n0, partFaces[kOcclusionL], 0, 128, 4, true, [&](const Texel& t) { return occlusionColour(fr, t); }));
    // Lash tips: per strip, 0 at the vertex nearest the eye centre, 1 at the farthest.
    std::vector<float> tip(m.v.size(), 0.0f);
    {
      std::vector<std::size_t> lashFaces = partFaces[kLashesL];
      lashFaces.insert(lashFaces.end(), partFaces[kLashesR].begin(), partFaces[kLashesR].end());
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
    }
    std::vector<std::size_t> lashFacesAll = partFaces[kLashesL];
    lashFacesAll.insert(lashFacesAll.end(), partFaces[kLashesR].begin(), partFaces[kLashesR].end());
    const int lashTex = texture(bake(m, n0, lashFacesAll, 6, 1024, 4, true, [&](const Texel& t) { return lashColour(t); }, &tip));

    // Materials, in the order the renderer draws opaque parts.
    j["materials"] = json::array();
    auto addMat = [&](json mat) {
      j["materials"].push_back(mat);
      return int(j["materials"].size()) - 1;
    };
    // Skin tone and iris colour here are the defaults (--skin 4, --eyes brown);
    // facsrig changes the factors at run time.
    const glm::vec4 skinTone(0.41f, 0.348f, 0.245f, 1.0f);  // Monk 4 (#eadaba) linear x 0.5 (src/render/appearance.cpp)
    const int mSkin = addMat(material("skin", skinTone, 0.5f, faceTex));
    const int mLips = addMat(material("lips", skinTone, 0.38f, faceTex));
    const int mHead = addMat(material("skin_head", skinTone, 0.55f, headTex));
    const int mCavity = addMat(material("mouth_cavity", {0.20f, 0.05f, 0.05f, 1}, 0.5f));
    const int mSocket = addMat(material("eye_socket", {0.55f, 0.25f, 0.22f, 1}, 0.35f));
    const int mGums = addMat(material("gums", {0.42f, 0.13f, 0.13f, 1}, 0.35f));
    const int mTongue = addMat(material("tongue", {0.36f, 0.11f, 0.11f, 1}, 0.45f));
    const int mTeeth = addMat(material("teeth", {0.85f, 0.82f, 0.72f, 1}, 0.3f));
    const int mSclera = addMat(material("sclera", {1, 1, 1, 1}, 0.12f, scleraTex));
    const int mIris = addMat(material("iris", {0.147f, 0.067f, 0.027f, 1}, 0.1f, irisTex));  // brown
    const int mIrisR = addMat(material("iris", {0.147f, 0.067f, 0.027f, 1}, 0.1f, irisTexR));
    json cornea = material("cornea", {1, 1, 1, 0.04f}, 0.03f);
    cornea["alphaMode"] = "BLEND";
    const int mCornea = addMat(cornea);
    json lac = material("lacrimal_fluid", {0.55f, 0.35f, 0.33f, 0.12f}, 0.05f);
    lac["alphaMode"] = "BLEND";
    const int mLacrimal = addMat(lac);
    json blend = material("eye_blend", {0.45f, 0.22f, 0.2f, 0.25f}, 0.4f);
    blend["alphaMode"] = "BLEND";
    const int mBlend = addMat(blend);
    json occl = material("eye_occlusion", {1, 1, 1, 1}, 1.0f, occlTex);
    occl["alphaMode"] = "BLEND";
    const int mOccl = addMat(occl);
    json lash = material("eyelashes", {1, 1, 1, 1}, 0.7f, lashTex);
    lash["alphaMode"] = "BLEND";
    lash["doubleSided"] = true;
    const int mLash = addMat(lash);

    // Triangles per material: lips split from the face by ICT's outer lip
    // contour (landmarks 48-59), the tongue from the gums as the component
    // reaching farthest back.
    std::map<int, std::vector<std::uint32_t>> tri;
    auto addTris = [&](int mat, const std::vector<std::uint32_t>& t) { tri[mat].insert(tri[mat].end(), t.begin(), t.end()); };
    {
      glm::vec2 lip[12];
      float lipZ = 1e9f;
      for (int i = 0; i < 12; ++i) lip[i] = glm::vec2(fr.lm[48 + std::size_t(i)]), lipZ = std::min(lipZ, fr.lm[48 + std::size_t(i)].z);
      const auto& t = lay.triangles[kFace];
      for (std::size_t k = 0; k < t.size(); k += 3) {
        const glm::vec3 c = (pos[t[k]] + pos[t[k + 1]] + pos[t[k + 2]]) / (3.0f * kToMetres) + pivot;
        bool inside = false;
        for (int a = 0, b = 11; a < 12; b = a++)
          if ((lip[a].y > c.y) != (lip[b].y > c.y) &&
              c.x < (lip[b].x - lip[a].x) * (c.y - lip[a].y) / (lip[b].y - lip[a].y) + lip[a].x)
            inside = !inside;
        const std::uint32_t tr[3] = {t[k], t[k + 1], t[k + 2]};
        tri[inside && c.z > lipZ - 1.0f ? mLips : mSkin].insert(tri[inside && c.z > lipZ - 1.0f ? mLips : mSkin].end(), tr, tr + 3);
      }
    }
    addTris(mHead, lay.triangles[kHeadNeck]);
    addTris(mCavity, lay.triangles[kMouthSocket]);
    addTris(mSocket, lay.triangles[kEyeSocketL]);
    addTris(mSocket, lay.triangles[kEyeSocketR]);
    {
      // Gums and tongue are one connected mesh: the tongue is what lies inside
      // the lower dental arch (behind the incisors, between the molars, below
      // the top of the lower teeth).
      float teethY = 0.0f, lowTop = -1e9f, incisorZ = -1e9f, halfWidth = 0.0f;
      const auto teeth = partVertices(kTeeth);
      for (std::size_t v : teeth) teethY += m.v[v].y;
      teethY /= float(teeth.size());
      for (std::size_t v : teeth)
        if (m.v[v].y < teethY) {
          lowTop = std::max(lowTop, m.v[v].y);
          incisorZ = std::max(incisorZ, m.v[v].z);
          halfWidth = std::max(halfWidth, std::abs(m.v[v].x));
        }
      const auto& t = lay.triangles[kGumsTongue];
      std::size_t tongueTris = 0;
      for (std::size_t k = 0; k < t.size(); k += 3) {
        const glm::vec3 c = (pos[t[k]] + pos[t[k + 1]] + pos[t[k + 2]]) / (3.0f * kToMetres) + pivot;
        const bool tongue = std::abs(c.x) < halfWidth - 0.45f && c.z < incisorZ - 0.45f && c.y < lowTop + 0.2f &&
                            c.y > lowTop - 2.5f;
        const int mat = tongue ? mTongue : mGums;
        tongueTris += tongue;
        tri[mat].insert(tri[mat].end(), t.begin() + std::ptrdiff_t(k), t.begin() + std::ptrdiff_t(k) + 3);
      }
      std::printf("facegen: gums and tongue: %zu of %zu triangles are tongue\n", tongueTris, t.size() / 3);
    }
    addTris(mTeeth, lay.triangles[kTeeth]);
    // ICT's sclera is the eye's outer shell, bulging over the iris: its front
    // cap (over the iris and a little beyond) is the clear cornea.
    for (Part sp : {kScleraL, kScleraR}) {
      const auto& t = lay.triangles[sp];
      const int e = sp == kScleraL ? 0 : 1;
      const float limbus = std::asin(std::clamp(fr.irisRadius[e] / fr.eyeRadius[e], 0.0f, 1.0f));
      for (std::size_t k = 0; k < t.size(); k += 3) {
        const glm::vec3 c = (pos[t[k]] + pos[t[k + 1]] + pos[t[k + 2]]) / (3.0f * kToMetres) + pivot;
        const float th = std::acos(std::clamp(glm::dot(glm::normalize(c - fr.eyeCentre[e]), fr.eyeAxis[e]), -1.0f, 1.0f));
        const int mat = th < limbus * 1.08f ? mCornea : mSclera;
        tri[mat].insert(tri[mat].end(), t.begin() + std::ptrdiff_t(k), t.begin() + std::ptrdiff_t(k) + 3);
      }
    }
    addTris(mIris, lay.triangles[kIrisL]);
    addTris(mIrisR, lay.triangles[kIrisR]);
    addTris(mLacrimal, lay.triangles[kLacrimalL]);
    addTris(mLacrimal, lay.triangles[kLacrimalR]);
    addTris(mBlend, lay.triangles[kEyeBlendL]);
    addTris(mBlend, lay.triangles[kEyeBlendR]);
    addTris(mOccl, lay.triangles[kOcclusionL]);
    addTris(mOccl, lay.triangles[kOcclusionR]);
    addTris(mLash, lay.triangles[kLashesL]);
    addTris(mLash, lay.triangles[kLashesR]);

    // Morph targets: sparse POSITION and NORMAL deltas sharing one index list.
    json attrs = {{"POSITION", g.addVec3(pos, true)}, {"NORMAL", g.addVec3(nrm, false)}, {"TEXCOORD_0", g.addVec2(lay.uv)}};
    json tjs = json::array(), tnames = json::array();
    std::size_t sparseTotal = 0;
    float maxDropped = 0.0f;
    for (const Shape& s : shapes) {
      std::vector<glm::vec3> p = m.v;
      for (std::size_t i = 0; i < p.size(); ++i) p[i] += s.d[i];
      const std::vector<glm::vec3> n1 = vertexNormals(m.f, p);
      std::vector<glm::vec3> dp(p.size()), dn(p.size());
      for (std::size_t i = 0; i < p.size(); ++i) dp[i] = s.d[i], dn[i] = n1[i] - n0[i];
      SparseTarget st = sparseTarget(lay, dp, dn, kSparseThreshold);
      if (std::getenv("FACEGEN_VERBOSE")) {
        std::size_t c2 = 0, c5 = 0;
        for (const glm::vec3& x : s.d) c2 += glm::length(x) > 2e-3f, c5 += glm::length(x) > 5e-3f;
        std::printf("  %-18s %6zu entries; >0.02 mm %6zu; >0.05 mm %6zu\n", s.name.c_str(), st.index.size(), c2, c5);
      }
      for (glm::vec3& x : st.position) x *= kToMetres;
      maxDropped = std::max(maxDropped, st.maxDropped);
      sparseTotal += st.index.size();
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
      tjs.push_back(tj);
      tnames.push_back(s.name);
    }
    json mesh = {{"name", "head"}, {"primitives", json::array()}, {"extras", {{"targetNames", tnames}}},
                 {"weights", std::vector<double>(shapes.size(), 0.0)}};
    std::size_t triangles = 0;
    for (const auto& [mat, t] : tri) {
      if (t.empty()) continue;
      triangles += t.size() / 3;
      mesh["primitives"].push_back(
          {{"attributes", attrs}, {"indices", g.addIndices(t)}, {"material", mat}, {"mode", 4}, {"targets", tjs}});
    }
    j["meshes"] = json::array({mesh});
    j["nodes"] = json::array({{{"name", "head"}, {"mesh", 0},
                               {"translation", {pivot.x * kToMetres, pivot.y * kToMetres, pivot.z * kToMetres}}}});
    {
      // The camera's framing box (src/model: Model::framingBounds): head and neck, the face
      // (nose tip) in the middle.
      float top = -1e9f, xMax = 0.0f;
      for (const glm::vec3& p : m.v) top = std::max(top, p.y), xMax = std::max(xMax, std::abs(p.x));
      const glm::vec3 c(0.0f, fr.lm[30].y, fr.lm[30].z - 6.0f);
      const glm::vec3 half(xMax * 0.92f, top - c.y + 0.4f, 10.0f);
      j["nodes"].push_back({{"name", "frame"},
                            {"translation", {c.x * kToMetres, c.y * kToMetres, c.z * kToMetres}},
                            {"scale", {half.x * kToMetres, half.y * kToMetres, half.z * kToMetres}}});
    }
    j["scenes"] = json::array({{{"name", "facsrig default head"}, {"nodes", {0, 1}}}});
    j["scene"] = 0;
    j["asset"]["copyright"] = "ICT-FaceKit (c) 2020 USC Institute for Creative Technologies, MIT licence; see NOTICE";
    const std::vector<std::uint8_t> glb = g.finish();
    writeFile(outDir + "/face.glb", glb.data(), glb.size());

    // Identity modes, quantised per mode (format: docs/face.md, "identity.bin").
    std::vector<std::uint8_t> id;
    for (char c : std::string("FRIDENT1")) id.push_back(std::uint8_t(c));
    put32(id, std::uint32_t(m.v.size()));
    put32(id, std::uint32_t(kIdentityModes));
    put32(id, std::uint32_t(nv));
    put32(id, 0);
    for (std::uint32_t t : lay.topo) put32(id, t);
    float worst = 0.0f;
    int wide = 0;
    for (const auto& mode : identity) {
      const QuantisedMode q = quantiseMode(mode, kIdentityMaxError);
      worst = std::max(worst, q.maxError);
      wide += q.bytes == 2;
      put32(id, std::uint32_t(q.bytes));
      std::uint32_t sb;
      std::memcpy(&sb, &q.scale, 4);
      put32(id, sb);
      for (std::int16_t v : q.q) {
        id.push_back(std::uint8_t(std::uint16_t(v) & 0xff));
        if (q.bytes == 2) id.push_back(std::uint8_t(std::uint16_t(v) >> 8));
      }
      while (id.size() % 4) id.push_back(0);
    }
    writeFile(outDir + "/identity.bin", id.data(), id.size());

    const std::string prof = makeProfile().dump(2) + "\n";
    writeFile(outDir + "/profile.json", prof.data(), prof.size());

    std::printf("facegen: %zu vertices (%zu ICT vertices, split at uv seams), %zu triangles, %zu primitives, "
                "%zu morph targets (%zu sparse entries, threshold %.3f mm, largest dropped delta %.4f mm), "
                "textures %zu bytes, face.glb %zu bytes\n",
                nv, m.v.size(), triangles, mesh["primitives"].size(), shapes.size(), sparseTotal,
                kSparseThreshold * 10.0f, maxDropped * 10.0f, textureBytes, glb.size());
    std::printf("facegen: identity.bin %zu bytes: %d modes (%d int16, %d int8), largest quantisation error %.4f mm\n",
                id.size(), kIdentityModes, wide, kIdentityModes - wide, worst * 1000.0f);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "facegen: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
