// Tests on the committed asset: assets/face/face.glb and profile.json.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <tiny_gltf.h>
#include <unordered_map>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

namespace {

struct Face {
  tinygltf::Model m;
  std::vector<std::string> targets;
  std::vector<glm::vec3> pos;  // head mesh, node-local metres
  std::map<std::string, std::vector<unsigned>> prim;  // material name -> triangle indices
  std::vector<std::string> nodeNames;

  glm::vec3 nodeT(const std::string& n) const {
    for (const auto& nd : m.nodes)
      if (nd.name == n && nd.translation.size() == 3)
        return glm::vec3(float(nd.translation[0]), float(nd.translation[1]), float(nd.translation[2]));
    return glm::vec3(0.0f);
  }
  std::vector<glm::vec3> readVec3(int acc) const {
    const auto& a = m.accessors[acc];
    std::vector<glm::vec3> out(a.count, glm::vec3(0.0f));
    if (a.bufferView >= 0) {
      const auto& bv = m.bufferViews[a.bufferView];
      std::memcpy(out.data(), m.buffers[bv.buffer].data.data() + bv.byteOffset + a.byteOffset, a.count * 12);
    }
    if (a.sparse.isSparse) {
      const auto& iv = m.bufferViews[a.sparse.indices.bufferView];
      const auto& vv = m.bufferViews[a.sparse.values.bufferView];
      const unsigned char* ip = m.buffers[iv.buffer].data.data() + iv.byteOffset + a.sparse.indices.byteOffset;
      const unsigned char* vp = m.buffers[vv.buffer].data.data() + vv.byteOffset + a.sparse.values.byteOffset;
      for (int i = 0; i < a.sparse.count; ++i) {
        unsigned idx = 0;
        if (a.sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) std::memcpy(&idx, ip + 4 * i, 4);
        else { unsigned short s; std::memcpy(&s, ip + 2 * i, 2); idx = s; }
        std::memcpy(&out[idx], vp + 12 * i, 12);
      }
    }
    return out;
  }
  std::vector<unsigned> readIndices(int acc) const {
    const auto& a = m.accessors[acc];
    const auto& bv = m.bufferViews[a.bufferView];
    std::vector<unsigned> out(a.count);
    const unsigned char* p = m.buffers[bv.buffer].data.data() + bv.byteOffset + a.byteOffset;
    for (std::size_t i = 0; i < a.count; ++i) {
      if (a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) std::memcpy(&out[i], p + 4 * i, 4);
      else { unsigned short s; std::memcpy(&s, p + 2 * i, 2); out[i] = s; }
    }
    return out;
  }
  int targetIndex(const std::string& n) const {
    auto it = std::find(targets.begin(), targets.end(), n);
    return it == targets.end() ? -1 : static_cast<int>(it - targets.begin());
  }
  std::vector<glm::vec3> delta(const std::string& n, const char* attr = "POSITION") const {
    int t = targetIndex(n);
    if (t < 0) return {};
    return readVec3(m.meshes[0].primitives[0].targets[t].at(attr));
  }
  std::vector<glm::vec3> posed(const std::map<std::string, float>& w) const {
    std::vector<glm::vec3> p = pos;
    for (auto& [n, x] : w) {
      auto d = delta(n);
      for (std::size_t i = 0; i < p.size(); ++i) p[i] += x * d[i];
    }
    return p;
  }
  std::set<unsigned> verts(const std::string& material) const {
    std::set<unsigned> s;
    auto it = prim.find(material);
    if (it != prim.end()) s.insert(it->second.begin(), it->second.end());
    return s;
  }
};

const Face& face() {
  static Face* f = [] {
    auto* x = new Face;
    tinygltf::TinyGLTF loader;
    std::string err, warn;
    const std::string path = std::string(FACE_ASSET_DIR) + "/face.glb";
    if (!loader.LoadBinaryFromFile(&x->m, &err, &warn, path)) {
      ADD_FAILURE() << path << ": " << err;
      return x;
    }
    const auto& mesh = x->m.meshes.at(0);
    const auto& tn = mesh.extras.Get("targetNames");
    for (std::size_t i = 0; i < tn.ArrayLen(); ++i) x->targets.push_back(tn.Get(static_cast<int>(i)).Get<std::string>());
    x->pos = x->readVec3(mesh.primitives.at(0).attributes.at("POSITION"));
    for (const auto& p : mesh.primitives) x->prim[x->m.materials.at(p.material).name] = x->readIndices(p.indices);
    for (const auto& n : x->m.nodes) x->nodeNames.push_back(n.name);
    return x;
  }();
  return *f;
}

const int kLateral[] = {1, 2, 4, 5, 6, 7, 9, 10, 11, 12, 13, 14, 15, 16, 20, 38, 41, 42, 43, 44, 46};
const int kMidline[] = {17, 18, 22, 23, 24, 25, 26, 27, 28, 39, 45};

}  // namespace

TEST(FaceAsset, NodesAndHierarchy) {
  const Face& f = face();
  ASSERT_FALSE(f.m.nodes.empty());
  int head = -1;
  for (std::size_t i = 0; i < f.m.nodes.size(); ++i)
    if (f.m.nodes[i].name == "head") head = static_cast<int>(i);
  ASSERT_GE(head, 0);
  EXPECT_EQ(f.m.nodes[head].mesh, 0);
  std::set<std::string> kids;
  for (int c : f.m.nodes[head].children) kids.insert(f.m.nodes[c].name);
  EXPECT_TRUE(kids.count("eye_L"));
  EXPECT_TRUE(kids.count("eye_R"));
  // L is the character's left: +X; eyes above the neck pivot and in front of it.
  EXPECT_GT(f.nodeT("eye_L").x, 0.02f);
  EXPECT_LT(f.nodeT("eye_R").x, -0.02f);
  EXPECT_GT(f.nodeT("eye_L").y, 0.03f);
  EXPECT_GT(f.nodeT("eye_L").z, 0.03f);
  EXPECT_NEAR(f.nodeT("eye_L").x, -f.nodeT("eye_R").x, 1e-6f);
}

TEST(FaceAsset, CountsMaterialsAndAttributes) {
  const Face& f = face();
  std::size_t verts = 0, tris = 0;
  for (const auto& mesh : f.m.meshes) {
    std::set<int> posAcc;
    for (const auto& p : mesh.primitives) {
      int a = p.attributes.at("POSITION");
      if (posAcc.insert(a).second) verts += f.m.accessors[a].count;
      tris += f.m.accessors[p.indices].count / 3;
      EXPECT_TRUE(p.attributes.count("NORMAL"));
      EXPECT_TRUE(p.attributes.count("TEXCOORD_0"));
    }
  }
  EXPECT_GE(verts, 10000u);
  EXPECT_GE(tris, 17000u);
  EXPECT_TRUE(f.m.meshes[0].primitives[0].attributes.count("TANGENT"));
  std::set<std::string> mats;
  for (const auto& m : f.m.materials) mats.insert(m.name);
  for (const char* n : {"skin", "lips", "brows", "eye", "cornea", "teeth", "tongue", "mouth_cavity", "lashes"})
    EXPECT_TRUE(mats.count(n)) << n;
  for (const auto& m : f.m.materials)
    if (m.name == "cornea") {
      EXPECT_EQ(m.alphaMode, "BLEND");
    }
  // Every primitive of the head mesh has the same targets.
  for (const auto& p : f.m.meshes[0].primitives) EXPECT_EQ(p.targets.size(), f.targets.size());
  // Images are embedded PNGs that decode.
  ASSERT_FALSE(f.m.images.empty());
  for (const auto& im : f.m.images) {
    EXPECT_EQ(im.mimeType, "image/png");
    EXPECT_GT(im.width, 0);
  }
}

TEST(FaceAsset, TargetNamesCoverTheCatalog) {
  const Face& f = face();
  for (int au : kLateral)
    for (const char* s : {"_L", "_R"}) EXPECT_GE(f.targetIndex("AU" + std::to_string(au) + s), 0) << au << s;
  for (int au : kMidline) EXPECT_GE(f.targetIndex("AU" + std::to_string(au)), 0) << au;
  for (const char* n : {"idle_mouth_up_L", "idle_mouth_up_R", "idle_mouth_down_L", "idle_mouth_down_R",
                        "idle_squint_L", "idle_squint_R"})
    EXPECT_GE(f.targetIndex(n), 0) << n;
}

TEST(FaceAsset, DeltasFiniteSparseAndNeutralUntouched) {
  const Face& f = face();
  const auto& prim = f.m.meshes[0].primitives[0];
  for (std::size_t t = 0; t < f.targets.size(); ++t) {
    for (const char* attr : {"POSITION", "NORMAL"}) {
      const auto& acc = f.m.accessors[prim.targets[t].at(attr)];
      EXPECT_TRUE(acc.sparse.isSparse) << f.targets[t] << " " << attr;
      EXPECT_LT(static_cast<std::size_t>(acc.sparse.count), acc.count) << f.targets[t];
      for (const glm::vec3& d : f.readVec3(prim.targets[t].at(attr))) {
        ASSERT_TRUE(std::isfinite(d.x) && std::isfinite(d.y) && std::isfinite(d.z)) << f.targets[t];
        if (std::string(attr) == "POSITION") {
          ASSERT_LT(glm::length(d), 0.06f) << f.targets[t];
        }
      }
    }
  }
  // All weights zero: the neutral mesh, exactly.
  std::map<std::string, float> zero;
  for (const auto& n : f.targets) zero[n] = 0.0f;
  auto p = f.posed(zero);
  for (std::size_t i = 0; i < p.size(); ++i) ASSERT_EQ(p[i], f.pos[i]);
  for (double w : f.m.meshes[0].weights) EXPECT_EQ(w, 0.0);
}

TEST(FaceAsset, JawDropLowersChinAndLowerTeeth) {
  const Face& f = face();
  const float eyeY = f.nodeT("eye_L").y;
  // Chin: the front-most midline skin vertex 90-130 mm below the eyes.
  int chin = -1;
  for (unsigned v : f.verts("skin")) {
    const glm::vec3& p = f.pos[v];
    if (std::abs(p.x) < 0.003f && p.y < eyeY - 0.09f && p.y > eyeY - 0.13f && (chin < 0 || p.z > f.pos[chin].z))
      chin = static_cast<int>(v);
  }
  ASSERT_GE(chin, 0);
  auto d = f.delta("AU26");
  EXPECT_LE(d[chin].y, -0.012f) << "chin drop " << d[chin].y;
  // Lower teeth: the lower half of the teeth vertices all move down; the upper ones stay.
  const std::set<unsigned> teethSet = f.verts("teeth");
  std::vector<unsigned> teeth(teethSet.begin(), teethSet.end());
  ASSERT_FALSE(teeth.empty());
  std::sort(teeth.begin(), teeth.end(), [&](unsigned a, unsigned b) { return f.pos[a].y < f.pos[b].y; });
  const std::size_t q = teeth.size() / 4;
  float mean = 0;
  for (std::size_t i = 0; i < q; ++i) {
    EXPECT_LT(d[teeth[i]].y, -0.0002f);
    mean += d[teeth[i]].y / float(q);
  }
  EXPECT_LT(mean, -0.006f);
  for (std::size_t i = teeth.size() - q; i < teeth.size(); ++i) EXPECT_LT(glm::length(d[teeth[i]]), 1e-6f);
  // The tongue goes with the jaw too.
  float tongue = 0;
  const std::set<unsigned> tongueSet = f.verts("tongue");
  for (unsigned v : tongueSet) tongue += d[v].y;
  EXPECT_LT(tongue / float(tongueSet.size()), -0.003f);
}

namespace {
bool rayTri(const glm::vec3& o, const glm::vec3& dir, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, float& t) {
  glm::vec3 e1 = b - a, e2 = c - a, p = glm::cross(dir, e2);
  float det = glm::dot(e1, p);
  if (std::abs(det) < 1e-14f) return false;
  float inv = 1.0f / det;
  glm::vec3 s = o - a;
  float u = glm::dot(s, p) * inv;
  if (u < 0 || u > 1) return false;
  glm::vec3 q = glm::cross(s, e1);
  float v = glm::dot(dir, q) * inv;
  if (v < 0 || u + v > 1) return false;
  t = glm::dot(e2, q) * inv;
  return t > 0;
}

// Count rays from the front that reach an eyeball before the lids, over each eye's opening.
int visibleEyeRays(const Face& f, const std::vector<glm::vec3>& p, std::string* where = nullptr) {
  int visible = 0;
  for (const char* eye : {"eye_L", "eye_R"}) {
    const glm::vec3 c = f.nodeT(eye);
    float r = 0;
    std::vector<glm::vec3> eyeTri;  // the eyeball's own triangles (ball and cornea), head frame
    for (const auto& mesh : f.m.meshes) {
      if (mesh.name != eye) continue;
      for (const auto& prim : mesh.primitives) {
        auto ep = f.readVec3(prim.attributes.at("POSITION"));
        for (const glm::vec3& q : ep) r = std::max(r, glm::length(q));
        for (unsigned i : f.readIndices(prim.indices)) eyeTri.push_back(c + ep[i]);
      }
    }
    std::vector<unsigned> tri;
    for (const char* mat : {"skin", "lashes", "brows"}) {
      auto it = f.prim.find(mat);
      if (it != f.prim.end()) tri.insert(tri.end(), it->second.begin(), it->second.end());
    }
    // Pre-select triangles near the eye.
    std::vector<unsigned> near;
    for (std::size_t i = 0; i + 2 < tri.size(); i += 3)
      if (glm::length(p[tri[i]] - c) < 2.5f * r) near.insert(near.end(), {tri[i], tri[i + 1], tri[i + 2]});
    for (float dx = -0.9f * r; dx <= 0.9f * r; dx += 0.04f * r)
      for (float dy = -0.7f * r; dy <= 0.7f * r; dy += 0.03f * r) {
        glm::vec3 o(c.x + dx, c.y + dy, c.z + 1.0f), dir(0, 0, -1);
        float tEye = 1e9f;
        for (std::size_t i = 0; i + 2 < eyeTri.size(); i += 3) {
          float t;
          if (rayTri(o, dir, eyeTri[i], eyeTri[i + 1], eyeTri[i + 2], t)) tEye = std::min(tEye, t);
        }
        if (tEye > 1e8f) continue;
        bool blocked = false;
        for (std::size_t i = 0; i + 2 < near.size() && !blocked; i += 3) {
          float t;
          if (rayTri(o, dir, p[near[i]], p[near[i + 1]], p[near[i + 2]], t) && t < tEye) blocked = true;
        }
        if (!blocked) {
          ++visible;
          if (where) *where += std::string(eye) + " at (" + std::to_string(dx * 1000) + ", " + std::to_string(dy * 1000) + ") mm; ";
        }
      }
  }
  return visible;
}
}  // namespace

TEST(FaceAsset, BlinkClosesTheLidsWithoutAGap) {
  const Face& f = face();
  EXPECT_GT(visibleEyeRays(f, f.pos), 100) << "neutral eyes should be open";
  std::string where;
  EXPECT_EQ(visibleEyeRays(f, f.posed({{"AU45", 1.0f}}), &where), 0) << where;
  EXPECT_EQ(visibleEyeRays(f, f.posed({{"AU43_L", 1.0f}, {"AU43_R", 1.0f}})), 0);
  // Half a blink leaves part of the eye visible.
  EXPECT_GT(visibleEyeRays(f, f.posed({{"AU45", 0.4f}})), 0);
}

TEST(FaceAsset, SmilePullsCornersUpAndOut) {
  const Face& f = face();
  int cl = -1, cr = -1;
  for (unsigned v : f.verts("lips")) {
    if (cl < 0 || f.pos[v].x > f.pos[cl].x) cl = static_cast<int>(v);
    if (cr < 0 || f.pos[v].x < f.pos[cr].x) cr = static_cast<int>(v);
  }
  ASSERT_GE(cl, 0);
  auto dl = f.delta("AU12_L"), dr = f.delta("AU12_R");
  EXPECT_GT(dl[cl].y, 0.002f);
  EXPECT_GT(dl[cl].x, 0.001f);
  EXPECT_GT(dr[cr].y, 0.002f);
  EXPECT_LT(dr[cr].x, -0.001f);
  // Corners move back too (oblique pull toward the cheekbone), and AU15 pulls them down.
  EXPECT_LT(dl[cl].z, 0.0f);
  EXPECT_LT(f.delta("AU15_L")[cl].y, -0.002f);
}

TEST(FaceAsset, InnerAndOuterBrowRaisers) {
  const Face& f = face();
  std::vector<unsigned> brow;
  for (unsigned v : f.verts("brows"))
    if (f.pos[v].x > 0) brow.push_back(v);
  ASSERT_GT(brow.size(), 20u);
  std::sort(brow.begin(), brow.end(), [&](unsigned a, unsigned b) { return f.pos[a].x < f.pos[b].x; });
  const std::size_t q = brow.size() / 5;
  auto meanUp = [&](const std::vector<glm::vec3>& d, bool inner) {
    float s = 0;
    for (std::size_t i = 0; i < q; ++i) s += d[inner ? brow[i] : brow[brow.size() - 1 - i]].y;
    return s / float(q);
  };
  auto a1 = f.delta("AU1_L"), a2 = f.delta("AU2_L"), a4 = f.delta("AU4_L");
  EXPECT_GT(meanUp(a1, true), 0.002f);
  EXPECT_GT(meanUp(a1, true), 2.0f * meanUp(a1, false));
  EXPECT_GT(meanUp(a2, false), 0.002f);
  EXPECT_GT(meanUp(a2, false), 2.0f * meanUp(a2, true));
  EXPECT_LT(meanUp(a4, true), -0.002f);
  // AU4 draws the brows together: the inner left brow moves toward -X.
  float dx = 0;
  for (std::size_t i = 0; i < q; ++i) dx += a4[brow[i]].x;
  EXPECT_LT(dx, 0.0f);
  // AU1_L leaves the right brow alone.
  for (unsigned v : f.verts("brows"))
    if (f.pos[v].x < -0.01f) {
      EXPECT_LT(glm::length(a1[v]), 1e-4f);
    }
}

TEST(FaceAsset, LeftTargetsMirrorRightTwins) {
  const Face& f = face();
  // Mirror map by position (0.05 mm grid).
  auto key = [](glm::vec3 p) {
    long x = std::lround(p.x * 20000.0f), y = std::lround(p.y * 20000.0f), z = std::lround(p.z * 20000.0f);
    return std::to_string(x) + "," + std::to_string(y) + "," + std::to_string(z);
  };
  std::unordered_map<std::string, unsigned> at;
  for (unsigned i = 0; i < f.pos.size(); ++i) at.emplace(key(f.pos[i]), i);
  std::vector<int> mir(f.pos.size(), -1);
  std::size_t found = 0, skin = 0, skinFound = 0;
  std::set<unsigned> skinV = f.verts("skin");
  for (unsigned i = 0; i < f.pos.size(); ++i) {
    glm::vec3 q = f.pos[i];
    q.x = -q.x;
    auto it = at.find(key(q));
    if (it != at.end()) { mir[i] = static_cast<int>(it->second); ++found; }
    if (skinV.count(i)) { ++skin; skinFound += mir[i] >= 0; }
  }
  EXPECT_GT(double(skinFound), 0.99 * double(skin));
  int pairs = 0;
  for (const std::string& n : f.targets) {
    if (n.size() < 2 || n.compare(n.size() - 2, 2, "_L") != 0) continue;
    const std::string r = n.substr(0, n.size() - 2) + "_R";
    ASSERT_GE(f.targetIndex(r), 0) << r;
    auto dl = f.delta(n), dr = f.delta(r);
    float worst = 0;
    for (std::size_t i = 0; i < dl.size(); ++i) {
      if (mir[i] < 0) continue;
      glm::vec3 m = dl[i];
      m.x = -m.x;
      worst = std::max(worst, glm::length(m - dr[mir[i]]));
    }
    EXPECT_LT(worst, 0.0005f) << n << " vs " << r;
    ++pairs;
  }
  EXPECT_GE(pairs, 24);
  // Midline targets are symmetric in themselves.
  for (int au : kMidline) {
    auto d = f.delta("AU" + std::to_string(au));
    float worst = 0;
    for (std::size_t i = 0; i < d.size(); ++i) {
      if (mir[i] < 0) continue;
      glm::vec3 m = d[i];
      m.x = -m.x;
      worst = std::max(worst, glm::length(m - d[mir[i]]));
    }
    EXPECT_LT(worst, 0.0005f) << "AU" << au;
  }
}

TEST(FaceAsset, LipsDoNotCrossAtFullIntensity) {
  const Face& f = face();
  // Along the midline the upper lip's lowest point stays above the lower lip's highest
  // front point for the lip AUs that keep the mouth closed.
  auto lips = f.verts("lips");
  const float eyeY = f.nodeT("eye_L").y;
  for (const char* t : {"AU23", "AU24", "AU28", "AU17", "AU18", "AU22"}) {
    auto p = f.posed({{t, 1.0f}});
    // Neutral: split the midline lip vertices at the contact height.
    float upMin = 1e9f, loMax = -1e9f;
    std::vector<unsigned> mid;
    for (unsigned v : lips)
      if (std::abs(f.pos[v].x) < 0.004f) mid.push_back(v);
    ASSERT_FALSE(mid.empty());
    float yc = 0;
    for (unsigned v : mid) yc += f.pos[v].y;
    yc /= float(mid.size());
    for (unsigned v : mid) {
      if (f.pos[v].y > yc) upMin = std::min(upMin, p[v].y);
      else loMax = std::max(loMax, p[v].y);
    }
    (void)eyeY;
    EXPECT_LE(loMax, upMin + 0.0015f) << t;
  }
}

TEST(FaceAsset, ProfileNamesOnlyWhatTheModelHas) {
  const Face& f = face();
  std::ifstream in(std::string(FACE_ASSET_DIR) + "/profile.json");
  ASSERT_TRUE(in);
  std::stringstream ss;
  ss << in.rdbuf();
  nlohmann::json p = nlohmann::json::parse(ss.str());
  EXPECT_EQ(p["format"], "facsrig-profile/1");
  std::set<std::string> nodes(f.nodeNames.begin(), f.nodeNames.end());
  auto checkEntry = [&](const std::string& where, const nlohmann::json& c) {
    for (const char* key : {"targets", "negative"}) {
      if (!c.contains(key)) continue;
      for (auto& [t, w] : c[key].items()) {
        EXPECT_GE(f.targetIndex(t), 0) << where << ": target " << t;
        EXPECT_TRUE(w.is_number() && std::isfinite(w.get<double>())) << where;
      }
    }
    for (const char* key : {"rotate", "translate"}) {
      if (!c.contains(key)) continue;
      for (const auto& r : c[key]) EXPECT_TRUE(nodes.count(r["node"].get<std::string>())) << where;
    }
  };
  for (auto& [k, c] : p["channels"].items()) checkEntry("/channels/" + k, c);
  for (auto& [k, c] : p["idle"].items()) checkEntry("/idle/" + k, c);
  for (int au : kLateral)
    for (const char* s : {"L", "R"}) EXPECT_TRUE(p["channels"].contains("AU" + std::to_string(au) + s));
  for (int au : kMidline) EXPECT_TRUE(p["channels"].contains("AU" + std::to_string(au)));
  for (int au = 51; au <= 58; ++au) EXPECT_TRUE(p["channels"].contains("AU" + std::to_string(au)));
  for (int au = 61; au <= 64; ++au) EXPECT_TRUE(p["channels"].contains("AU" + std::to_string(au)));
  // Every wrinkle map names a target and a texture.
  const auto& wr = f.m.meshes[0].extras.Get("wrinkles");
  ASSERT_TRUE(wr.IsArray());
  EXPECT_GE(wr.ArrayLen(), 9u);
  for (std::size_t i = 0; i < wr.ArrayLen(); ++i) {
    const auto& e = wr.Get(static_cast<int>(i));
    EXPECT_GE(f.targetIndex(e.Get("target").Get<std::string>()), 0);
    int tex = e.Get("normalTexture").GetNumberAsInt();
    EXPECT_GE(tex, 0);
    EXPECT_LT(tex, static_cast<int>(f.m.textures.size()));
  }
}
