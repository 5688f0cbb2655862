#include "ict.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace facegen {

namespace {
// First polygon of each part (README "Polygon indices"), eyeballs split as in
// its "Eyeball Details" table.
constexpr std::array<std::size_t, kPartCount + 1> kFirstFace{
    0, 9230, 11144, 13226, 13630, 14034, 17006, 21496, 22296, 23094, 23894,
    24692, 24855, 25018, 25033, 25048, 25176, 25304, 25844, 26384};
const char* const kPartNames[kPartCount] = {
    "face", "head_neck", "mouth_socket", "eye_socket_L", "eye_socket_R", "gums_tongue", "teeth",
    "sclera_L", "iris_L", "sclera_R", "iris_R", "lacrimal_fluid_L", "lacrimal_fluid_R", "eye_blend_L",
    "eye_blend_R", "eye_occlusion_L", "eye_occlusion_R", "eyelashes_L", "eyelashes_R"};
}  // namespace

const char* partName(Part p) { return kPartNames[p]; }

const std::array<int, 68> kLandmarks{
    1225, 1888, 1052, 367,  1719, 1722, 2199, 1447, 966,  3661, 4390, 3927, 3924, 2608, 3272, 4088, 3443,
    268,  493,  1914, 2044, 1401, 3615, 4240, 4114, 2734, 2509, 978,  4527, 4942, 4857, 1140, 2075, 1147,
    4269, 3360, 1507, 1542, 1537, 1528, 1518, 1511, 3742, 3751, 3756, 3721, 3725, 3732, 5708, 5695, 2081,
    0,    4275, 6200, 6213, 6346, 6461, 5518, 5957, 5841, 5702, 5711, 5533, 6216, 6207, 6470, 5517, 5966};

const char* const kPupilShapes[2] = {"PupilDilate_L", "PupilDilate_R"};

std::vector<std::string> ictExpressionNames() {
  return {"browDown_L", "browDown_R", "browInnerUp_L", "browInnerUp_R", "browOuterUp_L", "browOuterUp_R",
          "cheekPuff_L", "cheekPuff_R", "cheekSquint_L", "cheekSquint_R", "eyeBlink_L", "eyeBlink_R",
          "eyeLookDown_L", "eyeLookDown_R", "eyeLookIn_L", "eyeLookIn_R", "eyeLookOut_L", "eyeLookOut_R",
          "eyeLookUp_L", "eyeLookUp_R", "eyeSquint_L", "eyeSquint_R", "eyeWide_L", "eyeWide_R",
          "jawForward", "jawLeft", "jawOpen", "jawRight", "mouthClose", "mouthDimple_L", "mouthDimple_R",
          "mouthFrown_L", "mouthFrown_R", "mouthFunnel", "mouthLeft", "mouthLowerDown_L", "mouthLowerDown_R",
          "mouthPress_L", "mouthPress_R", "mouthPucker", "mouthRight", "mouthRollLower", "mouthRollUpper",
          "mouthShrugLower", "mouthShrugUpper", "mouthSmile_L", "mouthSmile_R", "mouthStretch_L",
          "mouthStretch_R", "mouthUpperUp_L", "mouthUpperUp_R", "noseSneer_L", "noseSneer_R",
          "cheekRaiser_L", "cheekRaiser_R"};
}

std::vector<Part> ictFaceParts(std::size_t faceCount, const std::string& source) {
  if (faceCount != kIctFaces)
    throw InputError(source + ": " + std::to_string(faceCount) + " faces, expected ICT's " +
                     std::to_string(kIctFaces) + " (the part ranges of ICT's README)");
  std::vector<Part> parts(faceCount);
  for (int p = 0; p < kPartCount; ++p)
    for (std::size_t f = kFirstFace[std::size_t(p)]; f < kFirstFace[std::size_t(p) + 1]; ++f) parts[f] = Part(p);
  return parts;
}

Layout buildLayout(const ObjMesh& m, const std::vector<Part>& parts) {
  Layout l;
  std::map<std::pair<int, int>, std::uint32_t> index;  // ordered: same bytes every run
  auto vertex = [&](int v, int t) {
    auto [it, added] = index.try_emplace({v, t}, std::uint32_t(l.topo.size()));
    if (added) {
      l.topo.push_back(std::uint32_t(v));
      const glm::vec2 uv = t >= 0 ? m.vt[std::size_t(t)] : glm::vec2(0.0f);
      l.uv.emplace_back(uv.x, 1.0f - uv.y);  // OBJ v points up, glTF's down
    }
    return it->second;
  };
  for (std::size_t fi = 0; fi < m.f.size(); ++fi) {
    const ObjFace& f = m.f[fi];
    std::uint32_t c[4];
    for (int k = 0; k < f.n; ++k) c[k] = vertex(f.v[std::size_t(k)], f.t[std::size_t(k)]);
    auto& out = l.triangles[std::size_t(parts[fi])];
    out.insert(out.end(), {c[0], c[1], c[2]});
    if (f.n == 4) out.insert(out.end(), {c[0], c[2], c[3]});
  }
  return l;
}

std::vector<glm::vec3> vertexNormals(const std::vector<ObjFace>& faces, const std::vector<glm::vec3>& p) {
  std::vector<glm::vec3> n(p.size(), glm::vec3(0.0f));
  for (const ObjFace& f : faces) {
    for (int k = 1; k + 1 < f.n; ++k) {
      const int a = f.v[0], b = f.v[std::size_t(k)], c = f.v[std::size_t(k) + 1];
      const glm::vec3 w = glm::cross(p[std::size_t(b)] - p[std::size_t(a)], p[std::size_t(c)] - p[std::size_t(a)]);
      n[std::size_t(a)] += w;
      n[std::size_t(b)] += w;
      n[std::size_t(c)] += w;
    }
  }
  for (glm::vec3& x : n) {
    const float len = glm::length(x);
    x = len > 1e-20f ? x / len : glm::vec3(0, 0, 1);
  }
  return n;
}

SparseTarget sparseTarget(const Layout& l, const std::vector<glm::vec3>& dp, const std::vector<glm::vec3>& dn,
                          float threshold) {
  SparseTarget t;
  for (std::size_t i = 0; i < l.topo.size(); ++i) {
    const std::uint32_t v = l.topo[i];
    const float len = glm::length(dp[v]);
    if (len > threshold) {
      t.index.push_back(std::uint32_t(i));
      t.position.push_back(dp[v]);
      t.normal.push_back(dn[v]);
    } else {
      t.maxDropped = std::max(t.maxDropped, len);
    }
  }
  return t;
}

std::vector<int> faceComponents(const ObjMesh& m, const std::vector<std::size_t>& faces) {
  std::vector<int> parent(m.v.size());
  for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = int(i);
  auto find = [&](int x) {
    while (parent[std::size_t(x)] != x) x = parent[std::size_t(x)] = parent[std::size_t(parent[std::size_t(x)])];
    return x;
  };
  for (std::size_t fi : faces) {
    const ObjFace& f = m.f[fi];
    for (int k = 1; k < f.n; ++k) {
      const int a = find(f.v[0]), b = find(f.v[std::size_t(k)]);
      if (a != b) parent[std::size_t(std::max(a, b))] = std::min(a, b);
    }
  }
  std::map<int, int> ids;  // root -> component number, in order of first face
  std::vector<int> out;
  for (std::size_t fi : faces) {
    const int r = find(m.f[fi].v[0]);
    auto [it, added] = ids.try_emplace(r, int(ids.size()));
    out.push_back(it->second);
  }
  return out;
}

QuantisedMode quantiseMode(const std::vector<glm::vec3>& d, float maxError) {
  QuantisedMode q;
  float hi = 0.0f;
  for (const glm::vec3& x : d) hi = std::max({hi, std::abs(x.x), std::abs(x.y), std::abs(x.z)});
  // Rounding error is at most half a step.
  q.bytes = hi / 127.0f * 0.5f < maxError ? 1 : 2;
  const float levels = q.bytes == 1 ? 127.0f : 32767.0f;
  q.scale = hi > 0.0f ? hi / levels : 1.0f;
  q.q.resize(d.size() * 3);
  for (std::size_t i = 0; i < d.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      const float v = d[i][k];
      const float r = std::clamp(std::round(v / q.scale), -levels, levels);
      q.q[i * 3 + std::size_t(k)] = std::int16_t(r);
      q.maxError = std::max(q.maxError, std::abs(r * q.scale - v));
    }
  return q;
}

}  // namespace facegen
