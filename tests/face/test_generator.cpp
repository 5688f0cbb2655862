// Unit tests of facegen's pieces on small synthetic inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <tiny_gltf.h>

#include "glb.hpp"
#include "head.hpp"
#include "mh_data.hpp"
#include "profile.hpp"
#include "rig.hpp"
#include "texture.hpp"

using namespace facegen;
using nlohmann::json;

namespace {

// A unit quad in the three.js 3.1 layout with two bones.
json tinyModel() {
  return json{{"vertices", {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}},
              {"uvs", {{0, 0, 1, 0, 1, 1, 0, 1}}},
              {"faces", {11, 0, 1, 2, 3, 0, 0, 1, 2, 3}},
              {"materials", {{{"DbgName", "body"}}}},
              {"influencesPerVertex", 4},
              {"skinIndices", {0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}},
              {"skinWeights", {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}},
              {"bones", {{{"name", "root____head"}, {"parent", -1}}, {{"name", "jaw____head"}, {"parent", 0}}}},
              {"metadata", {{"joint_pos_idxs", {{"jaw____head", {0, 1}}}}}}};
}

std::string errorOf(const json& j) {
  try {
    parseBaseMesh(j, "model.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(FacegenParse, ReadsTinyModel) {
  BaseMesh m = parseBaseMesh(tinyModel(), "model.json");
  ASSERT_EQ(m.pos.size(), 4u);
  ASSERT_EQ(m.faces.size(), 1u);
  EXPECT_EQ(m.faces[0].v[2], 2);
  EXPECT_EQ(m.bones[1], "jaw");  // "____head" suffix removed
  EXPECT_EQ(m.boneParent[1], 0);
  EXPECT_FLOAT_EQ(jointPos(m, "jaw____head").x, 0.5f);
}

TEST(FacegenParse, MissingKeyNamesFileAndPath) {
  json j = tinyModel();
  j.erase("vertices");
  EXPECT_EQ(errorOf(j), "model.json: /vertices: missing");
}

TEST(FacegenParse, BadFaceIndexNamesPlace) {
  json j = tinyModel();
  j["faces"][3] = 99;
  std::string e = errorOf(j);
  EXPECT_NE(e.find("model.json: /faces/0"), std::string::npos) << e;
  EXPECT_NE(e.find("out of range"), std::string::npos) << e;
}

TEST(FacegenParse, NonNumberAndBadLength) {
  json j = tinyModel();
  j["vertices"][4] = "x";
  EXPECT_EQ(errorOf(j), "model.json: /vertices/4: expected a number");
  j = tinyModel();
  j["vertices"].push_back(1.0);
  EXPECT_NE(errorOf(j).find("/vertices: length 13 is not a multiple of 3"), std::string::npos);
  j = tinyModel();
  j["skinWeights"].erase(j["skinWeights"].begin());
  EXPECT_NE(errorOf(j).find("model.json: /skinWeights"), std::string::npos);
}

TEST(FacegenParse, FileErrorsNameTheFile) {
  try {
    readJsonFile("/nonexistent/human.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/human.json: cannot open file");
  }
  const std::string path = ::testing::TempDir() + "facegen_bad.json";
  {
    std::ofstream(path) << "{\"vertices\": [1, 2,";
  }
  try {
    readJsonFile(path);
    FAIL();
  } catch (const InputError& e) {
    std::string w = e.what();
    EXPECT_EQ(w.rfind(path + ": not valid JSON at byte", 0), 0u) << w;
  }
  std::remove(path.c_str());
}

TEST(FacegenParse, ProxyFit) {
  BaseMesh m = parseBaseMesh(tinyModel(), "model.json");
  json p = {{"ref_vIdxs", {{0, 1, 2}}}, {"weights", {{0.5, 0.25, 0.25}}}, {"offsets", {{0, 0, 0.1}}},
            {"uvs", {{0, 0}}}, {"faces", json::array()}};
  Proxy px = parseProxy(p, "proxy.json");
  auto v = fitProxy(px, m, "proxy.json");
  ASSERT_EQ(v.size(), 1u);
  EXPECT_NEAR(v[0].x, 0.5f, 1e-6f);
  EXPECT_NEAR(v[0].y, 0.25f, 1e-6f);
  EXPECT_NEAR(v[0].z, 0.1f, 1e-6f);
  p["ref_vIdxs"][0][1] = 12;
  px = parseProxy(p, "proxy.json");
  try {
    fitProxy(px, m, "proxy.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("proxy.json: /ref_vIdxs/0"), std::string::npos);
  }
}

TEST(FacegenMesh, SubdivideQuadIntoFour) {
  Surf s;
  s.P = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}};
  s.W.assign(4, Weights{{0, 1.0f}});
  s.W[2] = Weights{{1, 1.0f}};
  s.vpart.assign(4, kSkin);
  s.lowerTeeth.assign(4, 0);
  s.UV = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  Surf::Face f;
  f.v = {0, 1, 2, 3};
  f.uv = {0, 1, 2, 3};
  s.F.push_back(f);
  Surf o = subdivide(s);
  EXPECT_EQ(o.P.size(), 9u);
  EXPECT_EQ(o.F.size(), 4u);
  // The centre vertex: average position and weights.
  EXPECT_EQ(o.P[8], glm::vec3(1, 1, 0));
  ASSERT_EQ(o.W[8].size(), 2u);
  EXPECT_FLOAT_EQ(o.W[8][0].second, 0.75f);
  Flat fl = flatten(o);
  EXPECT_EQ(fl.topo.size(), 9u);
  EXPECT_EQ(fl.indices[kSkin].size(), 24u);
  auto n = topoNormals(o, o.P);
  for (auto& x : n) EXPECT_NEAR(x.z, 1.0f, 1e-6f);
}

TEST(FacegenRig, CloseOnSphereKeepsRadius) {
  glm::vec3 c(1, 2, 3), p = c + glm::vec3(0.0f, 0.3f, 0.4f);
  glm::vec3 q = closeOnSphere(p, c, -0.2f);
  EXPECT_NEAR(glm::length(q - c), 0.5f, 1e-5f);
  EXPECT_LT(q.y, p.y);
  EXPECT_NEAR(q.x, c.x, 1e-6f);
  EXPECT_EQ(closeOnSphere(c, c, 0.3f), c);
}

TEST(FacegenRig, SkinPoseChildFollowsParent) {
  Surf s;
  s.P = {{0, 0, 1}, {0, 0, 2}};
  s.W = {Weights{{1, 1.0f}}, Weights{{0, 0.5f}, {1, 0.5f}}};
  s.vpart.assign(2, kSkin);
  BoneTable b;
  b.names = {"head", "jaw", "chin"};
  b.parent = {-1, 0, 1};
  std::vector<glm::vec3> heads = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  auto q = skinPose(s, b, heads, {BonePose{1, {1, 0, 0}, 90.0f, glm::vec3(0.0f)}});
  EXPECT_NEAR(q[0].y, -1.0f, 1e-5f);  // rotated by the jaw
  EXPECT_NEAR(q[0].z, 0.0f, 1e-5f);
  EXPECT_NEAR(q[1].y, -1.0f, 1e-5f);  // half on the head, half on the jaw
  EXPECT_NEAR(q[1].z, 1.0f, 1e-5f);
  EXPECT_TRUE(b.isDescendant(2, 0));
  EXPECT_FALSE(b.isDescendant(0, 2));
  EXPECT_FLOAT_EQ(smoothstep(0, 1, 0.5f), 0.5f);
}

TEST(FacegenTexture, NoiseAndPngDeterministic) {
  float a = valueNoise(glm::vec3(1.3f, 2.7f, 0.1f));
  EXPECT_EQ(a, valueNoise(glm::vec3(1.3f, 2.7f, 0.1f)));
  for (int i = 0; i < 100; ++i) {
    float v = valueNoise(glm::vec3(i * 0.37f, i * 0.11f, -i * 0.7f));
    EXPECT_GE(v, 0.0f);
    EXPECT_LE(v, 1.0f);
  }
  Image img{8, 8, 3, std::vector<unsigned char>(192, 7)};
  auto p1 = encodePng(img), p2 = encodePng(img);
  ASSERT_GT(p1.size(), 8u);
  EXPECT_EQ(p1, p2);
  EXPECT_EQ(p1[1], 'P');
  glm::vec2 front = eyeUvOf(glm::vec3(0, 0, 1));
  EXPECT_NEAR(front.x, 0.5f, 1e-6f);
  EXPECT_NEAR(front.y, 0.5f, 1e-6f);
  EXPECT_GT(browMask(glm::vec3(0.3f, 7.55f, 2.0f)), 0.5f);
  EXPECT_EQ(browMask(glm::vec3(0.0f, 7.55f, 2.0f)), 0.0f);
}

TEST(FacegenGlb, SparseRoundTripThroughTinygltf) {
  GlbBuilder g;
  std::vector<glm::vec3> pos = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  int pa = g.addVec3(pos, true);
  int ia = g.addIndices({0, 1, 2});
  int ta = g.addSparseVec3(3, {2}, {glm::vec3(0, 0.5f, 0)}, true);
  auto& j = g.doc();
  j["meshes"] = json::array({{{"primitives", {{{"attributes", {{"POSITION", pa}}}, {"indices", ia}, {"targets", {{{"POSITION", ta}}}}}}},
                              {"extras", {{"targetNames", {"T"}}}}}});
  j["nodes"] = json::array({{{"mesh", 0}, {"name", "n"}}});
  j["scenes"] = json::array({{{"nodes", {0}}}});
  j["scene"] = 0;
  std::vector<unsigned char> glb = g.finish();
  EXPECT_EQ(glb.size() % 4, 0u);
  std::string js;
  std::vector<unsigned char> bin;
  ASSERT_TRUE(splitGlb(glb, js, bin));
  EXPECT_EQ(g.finish(), glb);
  tinygltf::Model m;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  ASSERT_TRUE(loader.LoadBinaryFromMemory(&m, &err, &warn, glb.data(), static_cast<unsigned>(glb.size()))) << err;
  const auto& acc = m.accessors[m.meshes[0].primitives[0].targets[0].at("POSITION")];
  EXPECT_TRUE(acc.sparse.isSparse);
  EXPECT_EQ(acc.sparse.count, 1);
  EXPECT_EQ(acc.count, 3u);
  EXPECT_EQ(m.meshes[0].extras.Get("targetNames").Get(0).Get<std::string>(), "T");
}

TEST(FacegenProfile, NamesEveryCatalogChannel) {
  json p = makeProfile();
  EXPECT_EQ(p["format"], "facsrig-profile/1");
  for (int au : {1, 2, 4, 5, 6, 7, 9, 10, 11, 12, 13, 14, 15, 16, 20, 38, 41, 42, 43, 44, 46}) {
    EXPECT_TRUE(p["channels"].contains("AU" + std::to_string(au) + "L")) << au;
    EXPECT_TRUE(p["channels"].contains("AU" + std::to_string(au) + "R")) << au;
  }
  for (int au : {17, 18, 22, 23, 24, 25, 26, 27, 28, 39, 45, 51, 52, 53, 54, 55, 56, 57, 58, 61, 62, 63, 64})
    EXPECT_TRUE(p["channels"].contains("AU" + std::to_string(au))) << au;
  for (const char* c : {"mouth_L", "mouth_R", "eyelid_L", "eyelid_R", "neck_twist", "neck_tilt"})
    EXPECT_TRUE(p["idle"].contains(c)) << c;
  // Curves increase from 0 to 5.
  auto check = [](const json& c) {
    double last = -1;
    for (const auto& pt : c) {
      EXPECT_GT(pt[0].get<double>(), last);
      last = pt[0].get<double>();
    }
    EXPECT_EQ(c.front()[0].get<double>(), 0.0);
    EXPECT_EQ(c.back()[0].get<double>(), 5.0);
  };
  check(p["curve"]);
  for (auto& [k, v] : p["channels"].items())
    if (v.contains("curve")) check(v["curve"]);
  // The target list knows every target the profile names.
  auto names = targetNames();
  for (auto& [k, v] : p["channels"].items()) {
    if (!v.contains("targets")) continue;
    for (auto& [t, w] : v["targets"].items()) EXPECT_NE(std::find(names.begin(), names.end(), t), names.end()) << t;
  }
}
