// The glTF loader on real files: what it reads, and that bad input of every
// kind gives an error naming the file and the place, never a crash.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "model/gltf_loader.hpp"
#include "test_glb.hpp"

namespace facsrig::test {
namespace {

using model::loadModel;
using model::loadModelFromMemory;
using model::Model;

Model load(const std::vector<std::uint8_t>& bytes) {
  auto m = loadModelFromMemory(bytes, "test.glb", ".");
  if (auto* e = std::get_if<std::string>(&m)) ADD_FAILURE() << *e;
  return std::get_if<Model>(&m) ? std::get<Model>(std::move(m)) : Model{};
}

std::string error(const std::vector<std::uint8_t>& bytes) {
  auto m = loadModelFromMemory(bytes, "bad.glb", ".");
  if (std::holds_alternative<Model>(m)) return "";
  return std::get<std::string>(m);
}

TEST(GltfLoader, ReadsMeshesTargetsMaterialsAndNodes) {
  for (bool sparse : {false, true}) {
    PanelScene s;
    s.targets = {"shift", "still"};
    s.panelMoves = {{0.4f, 0, 0}, {0, 0, 0}};
    s.sparse = sparse;
    const Model m = load(panelGlb(s));
    ASSERT_EQ(m.meshes.size(), 1u);
    EXPECT_EQ(m.meshes[0].targetNames, (std::vector<std::string>{"shift", "still"}));
    ASSERT_EQ(m.meshes[0].primitives.size(), 2u);
    ASSERT_EQ(m.meshes[0].streams.size(), 2u);
    const auto& panel = m.meshes[0].streams[m.meshes[0].primitives[1].stream];
    ASSERT_EQ(panel.targets.size(), 2u);
    // Deltas are kept sparsely: the panel's 4 vertices move, the plane's none.
    EXPECT_EQ(panel.targets[0].vertex.size(), 4u);
    EXPECT_FLOAT_EQ(panel.targets[0].position[2].x, 0.4f);
    EXPECT_TRUE(panel.targets[1].vertex.empty());
    EXPECT_TRUE(m.meshes[0].streams[m.meshes[0].primitives[0].stream].targets[0].vertex.empty());
    ASSERT_EQ(m.materials.size(), 2u);
    EXPECT_EQ(m.materials[1].name, "panel");
    EXPECT_NEAR(m.materials[0].baseColor.b, 0.3f, 1e-6);
    ASSERT_EQ(m.nodes.size(), 2u);
    EXPECT_EQ(m.findNode("head"), 1);
    EXPECT_EQ(m.nodes[1].parent, 0);
    EXPECT_EQ(m.roots, std::vector<int>{0});
    EXPECT_EQ(m.triangleCount(), 4u);
    const auto b = m.restBounds();
    EXPECT_FLOAT_EQ(b.min.x, -1.0f);
    EXPECT_FLOAT_EQ(b.max.z, 0.05f);
  }
}

// Dense targets (every vertex written, most moving a hair's breadth, as
// scanned shapes do) keep only the vertices whose delta could show: over a
// millionth of the bounds' diagonal in position, or over 1e-4 in normal.
TEST(GltfLoader, DenseTargetsDropDeltasNoImageCouldShow) {
  GlbBuilder b;
  const std::vector<glm::vec3> pos{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};  // diagonal sqrt(2)
  const std::vector<glm::vec3> nrm(4, glm::vec3(0, 0, 1));
  const std::vector<glm::vec3> dp{{1e-8f, 0, 0}, {0, 1e-3f, 0}, {0, 0, 0}, {0, 0, 2e-6f}};
  const std::vector<glm::vec3> dn{{1e-6f, 0, 0}, {0, 0, 0}, {0.01f, 0, 0}, {0, 0, 0}};
  nlohmann::json prim = {{"attributes", {{"POSITION", b.vec3Accessor(pos, true)}, {"NORMAL", b.vec3Accessor(nrm, false)}}},
                         {"indices", b.indexAccessor({0, 1, 2, 0, 2, 3})},
                         {"targets", {{{"POSITION", b.vec3Accessor(dp, true)}, {"NORMAL", b.vec3Accessor(dn, false)}}}}};
  nlohmann::json& j = b.doc();
  j["meshes"] = nlohmann::json::array({{{"name", "quad"}, {"primitives", {prim}}}});
  j["nodes"] = nlohmann::json::array({{{"name", "quad"}, {"mesh", 0}}});
  j["scenes"] = nlohmann::json::array({{{"nodes", {0}}}});
  j["scene"] = 0;
  const Model m = load(b.build());
  ASSERT_EQ(m.meshes.size(), 1u);
  const auto& t = m.meshes[0].streams[0].targets.at(0);
  // Vertex 0 moves 1e-8 (under 1.4e-6) with a 1e-6 normal change: dropped.
  // Vertex 1 moves 1 mm, vertex 3 moves 2e-6 (over the tolerance), vertex 2
  // stays put but its normal turns: all three kept, with both deltas.
  EXPECT_EQ(t.vertex, (std::vector<std::uint32_t>{1, 2, 3}));
  ASSERT_EQ(t.position.size(), 3u);
  ASSERT_EQ(t.normal.size(), 3u);
  EXPECT_FLOAT_EQ(t.position[0].y, 1e-3f);
  EXPECT_FLOAT_EQ(t.normal[1].x, 0.01f);
  EXPECT_FLOAT_EQ(t.position[2].z, 2e-6f);
}

TEST(GltfLoader, ReadsTextGltfWithExternalBuffer) {
  // The same scene as .gltf + .bin: JSON from the GLB's first chunk.
  const auto glb = panelGlb({});
  const std::uint32_t jsonLen = std::uint32_t(glb[12]) | std::uint32_t(glb[13]) << 8 | std::uint32_t(glb[14]) << 16;
  nlohmann::json j = nlohmann::json::parse(std::string(glb.begin() + 20, glb.begin() + 20 + jsonLen));
  const std::size_t binAt = 20 + jsonLen + 8;
  const std::vector<std::uint8_t> bin(glb.begin() + std::ptrdiff_t(binAt), glb.end());
  j["buffers"][0]["uri"] = "panel.bin";
  const std::string dir = tempDir();
  ASSERT_TRUE(writeFile(dir + "/panel.bin", bin));
  const std::string text = j.dump(2);
  ASSERT_TRUE(writeFile(dir + "/panel.gltf", std::vector<std::uint8_t>(text.begin(), text.end())));
  auto m = loadModel(dir + "/panel.gltf");
  ASSERT_TRUE(std::holds_alternative<Model>(m)) << std::get<std::string>(m);
  EXPECT_EQ(std::get<Model>(m).meshes[0].targetNames[0], "shift");
}

TEST(GltfLoader, MissingFileNotGltfAndNoMeshAreNamed) {
  auto missing = loadModel("/nonexistent/face.glb");
  ASSERT_TRUE(std::holds_alternative<std::string>(missing));
  EXPECT_NE(std::get<std::string>(missing).find("/nonexistent/face.glb: cannot open file: No such file or directory"), std::string::npos);

  const std::string text = "hello, I am not a model";
  EXPECT_NE(error({text.begin(), text.end()}).find("bad.glb: not a glTF file"), std::string::npos);

  const std::string noMesh = R"({"asset": {"version": "2.0"}, "nodes": [{"name": "a"}]})";
  EXPECT_NE(error({noMesh.begin(), noMesh.end()}).find("bad.glb: /meshes: the file has no mesh"), std::string::npos);

  EXPECT_NE(error({}).find("not a glTF file"), std::string::npos);
}

TEST(GltfLoader, TruncatedGlbSaysSo) {
  auto bytes = panelGlb({});
  bytes.resize(bytes.size() - 10);
  EXPECT_NE(error(bytes).find("truncated GLB"), std::string::npos) << error(bytes);
  bytes.resize(10);
  EXPECT_NE(error(bytes).find("truncated GLB"), std::string::npos) << error(bytes);
}

// Edits the GLB's JSON and rebuilds it, for targeted bad files.
std::vector<std::uint8_t> editJson(const std::vector<std::uint8_t>& glb,
                                   const std::function<void(nlohmann::json&)>& edit) {
  const std::uint32_t len = std::uint32_t(glb[12]) | std::uint32_t(glb[13]) << 8 | std::uint32_t(glb[14]) << 16;
  nlohmann::json j = nlohmann::json::parse(std::string(glb.begin() + 20, glb.begin() + 20 + len));
  edit(j);
  std::string text = j.dump();
  while (text.size() % 4) text.push_back(' ');
  std::vector<std::uint8_t> out(glb.begin(), glb.begin() + 12);
  const std::vector<std::uint8_t> rest(glb.begin() + 20 + len, glb.end());
  auto u32 = [&](std::uint32_t v) {
    for (int k = 0; k < 4; ++k) out.push_back(std::uint8_t(v >> (8 * k)));
  };
  u32(std::uint32_t(text.size()));
  u32(0x4E4F534A);
  out.insert(out.end(), text.begin(), text.end());
  out.insert(out.end(), rest.begin(), rest.end());
  const std::uint32_t total = std::uint32_t(out.size());
  for (int k = 0; k < 4; ++k) out[8 + std::size_t(k)] = std::uint8_t(total >> (8 * k));
  return out;
}

TEST(GltfLoader, BadAccessorsIndicesAndCountsNameThePlace) {
  const auto glb = panelGlb({});
  struct Case {
    std::function<void(nlohmann::json&)> edit;
    std::string expect;
  };
  const std::vector<Case> cases{
      {[](auto& j) { j["accessors"][1]["count"] = 4000; }, "/accessors/1"},
      {[](auto& j) { j["accessors"][1]["count"] = 2147483647; }, "exceed the limit"},
      {[](auto& j) { j["accessors"][1]["byteOffset"] = 1000000; }, "/accessors/1"},
      {[](auto& j) { j["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 99; }, "accessor 99 does not exist"},
      {[](auto& j) { j["meshes"][0]["primitives"][0]["material"] = 7; }, "/meshes/0/primitives/0/material"},
      {[](auto& j) { j["meshes"][0]["extras"]["targetNames"] = {"a", "b", "c"}; }, "/meshes/0/extras/targetNames"},
      {[](auto& j) { j["nodes"][1]["children"] = {0}; }, "cycle"},
      {[](auto& j) { j["nodes"][0]["children"] = {5}; }, "/nodes/0/children/0"},
      {[](auto& j) { j["accessors"][0]["sparse"]["count"] = 9; }, "/accessors/0/sparse"},
      {[](auto& j) { j["meshes"][0]["extras"]["wrinkles"] = {{{"target", "shift"}, {"normalTexture", 0}}}; },
       "/meshes/0/extras/wrinkles: per-target wrinkle maps are no longer read; use extras.wrinkleMap"},
      {[](auto& j) { j["materials"][0]["alphaMode"] = "SHINY"; }, "/materials/0/alphaMode"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string e = error(editJson(glb, cases[i].edit));
    EXPECT_NE(e.find("bad.glb"), std::string::npos) << "case " << i << ": " << e;
    EXPECT_NE(e.find(cases[i].expect), std::string::npos) << "case " << i << ": " << e;
  }
  // An index pointing past the plane's 4 vertices: patch the first index in the binary chunk.
  const std::uint32_t len = std::uint32_t(glb[12]) | std::uint32_t(glb[13]) << 8 | std::uint32_t(glb[14]) << 16;
  const auto j = nlohmann::json::parse(std::string(glb.begin() + 20, glb.begin() + 20 + len));
  const int indices = j["meshes"][0]["primitives"][0]["indices"];
  const int view = j["accessors"][std::size_t(indices)]["bufferView"];
  const std::size_t at = 20 + len + 8 + j["bufferViews"][std::size_t(view)]["byteOffset"].get<std::size_t>();
  auto bad = glb;
  bad[at] = 9;
  EXPECT_NE(error(bad).find("/meshes/0/primitives/0/indices: index 9 at element 0 is out of range (4 vertices)"),
            std::string::npos)
      << error(bad);
}

// The panel with a 1x1 texture and one wrinkle region driven by "shift", whose
// mask (0, 0.5, 1, 0.25 per vertex) lives in a second, data-uri buffer.
void addWrinkleMap(nlohmann::json& j, const char* maskBase64 = "AAAAAAAAAD8AAIA/AACAPg==") {
  j["buffers"].push_back({{"byteLength", 16}, {"uri", std::string("data:application/octet-stream;base64,") + maskBase64}});
  j["bufferViews"].push_back({{"buffer", int(j["buffers"].size()) - 1}, {"byteOffset", 0}, {"byteLength", 16}});
  j["accessors"].push_back(
      {{"bufferView", int(j["bufferViews"].size()) - 1}, {"componentType", 5126}, {"count", 4}, {"type", "SCALAR"}});
  j["images"] = {{{"uri", "data:image/png;base64,iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mNk+M9QDwADhgGAWjR9awAAAABJRU5ErkJggg=="}}};
  j["textures"] = {{{"source", 0}}};
  j["meshes"][0]["extras"]["wrinkleMap"] = {
      {"normalTexture", 0},
      {"regions", {{{"name", "brow"}, {"targets", {{"shift", 0.5}}}, {"mask", int(j["accessors"].size()) - 1}}}}};
}

TEST(GltfLoader, ReadsSkins) {
  GlbBuilder b;
  skinnedBar(b);
  const Model m = load(b.build());
  ASSERT_EQ(m.skins.size(), 1u);
  EXPECT_EQ(m.skins[0].name, "bones");
  EXPECT_EQ(m.skins[0].joints, (std::vector<int>{0, 1}));
  EXPECT_FLOAT_EQ(m.skins[0].inverseBind[0][3][1], 0.5f);  // column 3, row 1: the move up to undo root's
  EXPECT_EQ(m.skins[0].inverseBind[1], glm::mat4(1.0f));
  ASSERT_EQ(m.nodes.size(), 3u);
  EXPECT_EQ(m.nodes[2].skin, 0);
  EXPECT_EQ(m.nodes[0].skin, -1);
  const auto& s = m.meshes[0].streams[0];
  ASSERT_EQ(s.joints.size(), 10u);
  ASSERT_EQ(s.weights.size(), 10u);
  EXPECT_EQ(s.joints[0], glm::u16vec4(0, 1, 0, 0));
  EXPECT_EQ(s.weights[0], glm::vec4(1, 0, 0, 0));
  EXPECT_EQ(s.weights[4], glm::vec4(0.5f, 0.5f, 0, 0));
  EXPECT_EQ(s.weights[9], glm::vec4(0, 1, 0, 0));  // 2 on "tip" alone, normalised
  // The bounds place skinned vertices by their joints: the bar's node offset (x = 5) is not applied.
  const model::Bounds r = m.restBounds();
  EXPECT_NEAR(r.min.x, -0.1f, 1e-5f);
  EXPECT_NEAR(r.max.x, 0.1f, 1e-5f);
  EXPECT_NEAR(r.min.y, -0.5f, 1e-5f);
  EXPECT_NEAR(r.max.y, 0.5f, 1e-5f);
}

TEST(GltfLoader, BadSkinsNameThePlace) {
  GlbBuilder b;
  skinnedBar(b);
  const auto glb = b.build();
  struct Case {
    std::function<void(nlohmann::json&)> edit;
    std::string expect;
  };
  auto attrs = [](nlohmann::json& j) -> nlohmann::json& { return j["meshes"][0]["primitives"][0]["attributes"]; };
  const std::vector<Case> cases{
      {[&](auto& j) { attrs(j).erase("WEIGHTS_0"); }, "bad.glb: /meshes/0/primitives/0/attributes: JOINTS_0 without WEIGHTS_0"},
      {[&](auto& j) { attrs(j).erase("JOINTS_0"); }, "bad.glb: /meshes/0/primitives/0/attributes: WEIGHTS_0 without JOINTS_0"},
      {[&](nlohmann::json& j) { j["accessors"][std::size_t(attrs(j)["JOINTS_0"].get<int>())]["normalized"] = true; },
       "/attributes/JOINTS_0: must be unsigned bytes or shorts, not normalized"},
      {[&](nlohmann::json& j) { j["accessors"][std::size_t(attrs(j)["WEIGHTS_0"].get<int>())]["type"] = "VEC3"; },
       "expected 4 for /meshes/0/primitives/0/attributes/WEIGHTS_0"},
      {[](auto& j) { j["nodes"][2]["skin"] = 5; }, "bad.glb: /nodes/2/skin: skin 5 does not exist"},
      {[](auto& j) { j["skins"][0]["joints"] = {0, 99}; }, "bad.glb: /skins/0/joints/1: node 99 does not exist"},
      {[](auto& j) { j["skins"][0]["joints"] = nlohmann::json::array(); }, "/skins/0/joints: a skin needs at least one joint"},
      {[](auto& j) { j["skins"][0]["joints"] = {0}; }, "bad.glb: /nodes/2/skin: mesh 0 uses joint 1, skin 0 has 1"},
      {[](auto& j) { j["skins"][0]["joints"] = {0, 0}; }, "bad.glb: /skins/0/joints/1: node 0 is already a joint of this skin"},
      {[](nlohmann::json& j) { j["accessors"][std::size_t(j["skins"][0]["inverseBindMatrices"].get<int>())]["componentType"] = 5123; },
       "bad.glb: /skins/0/inverseBindMatrices: must be FLOAT matrices"},
      {[](auto& j) {
         j["nodes"].push_back({{"name", "copy"}, {"mesh", 0}});
         j["scenes"][0]["nodes"].push_back(3);
       },
       "bad.glb: /nodes/3/skin: mesh 0 is skinned, and node 2 shows it with skin 0; every node showing a skinned mesh needs the same skin"},
      {[](nlohmann::json& j) { j["accessors"][std::size_t(j["skins"][0]["inverseBindMatrices"].get<int>())]["count"] = 1; },
       "bad.glb: /skins/0/inverseBindMatrices: 1 matrices for 2 joints"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string e = error(editJson(glb, cases[i].edit));
    EXPECT_NE(e.find(cases[i].expect), std::string::npos) << "case " << i << ": " << e;
  }
  GlbBuilder neg;
  skinnedBar(neg, {.topWeight = -1.0f});
  EXPECT_NE(error(neg.build()).find("/attributes/WEIGHTS_0: vertex 8: weights must be finite and not negative"),
            std::string::npos)
      << error(neg.build());
}

TEST(GltfLoader, ReadsTheWrinkleMap) {
  const Model m = load(editJson(panelGlb({}), [](auto& j) { addWrinkleMap(j); }));
  ASSERT_EQ(m.meshes.size(), 1u);
  const model::WrinkleMap& w = m.meshes[0].wrinkleMap;
  EXPECT_EQ(w.texture, 0);
  ASSERT_EQ(w.regions.size(), 1u);
  EXPECT_EQ(w.regions[0].name, "brow");
  ASSERT_EQ(w.regions[0].drives.size(), 1u);
  EXPECT_EQ(w.regions[0].drives[0].target, 0u);
  EXPECT_FLOAT_EQ(w.regions[0].drives[0].gain, 0.5f);
  EXPECT_EQ(w.regions[0].vertex, (std::vector<std::uint32_t>{1, 2, 3}));  // only the non-zero weights
  EXPECT_EQ(w.regions[0].weight, (std::vector<float>{0.5f, 1.0f, 0.25f}));
}

TEST(GltfLoader, BadWrinkleMapsNameTheJsonPath) {
  const auto glb = editJson(panelGlb({}), [](auto& j) { addWrinkleMap(j); });
  struct Case {
    std::function<void(nlohmann::json&)> edit;
    std::string expect;
  };
  auto map = [](auto& j) -> nlohmann::json& { return j["meshes"][0]["extras"]["wrinkleMap"]; };
  const std::vector<Case> cases{
      {[&](auto& j) { map(j) = 3; }, "/meshes/0/extras/wrinkleMap: must be an object with \"normalTexture\" and \"regions\""},
      {[&](auto& j) { map(j)["normalTexture"] = 4; }, "/meshes/0/extras/wrinkleMap/normalTexture: must be a texture index (0-0)"},
      {[&](auto& j) { map(j)["regions"] = "brow"; }, "/meshes/0/extras/wrinkleMap/regions: must be an array"},
      {[&](auto& j) { map(j)["regions"][0].erase("mask"); }, "/meshes/0/extras/wrinkleMap/regions/0: must be an object with"},
      {[&](auto& j) { map(j)["regions"][0]["name"] = 7; }, "/meshes/0/extras/wrinkleMap/regions/0/name: must be a string"},
      {[&](auto& j) { map(j)["regions"][0]["targets"] = {{"nope", 1}}; },
       "/meshes/0/extras/wrinkleMap/regions/0/targets/nope: no morph target named \"nope\""},
      {[&](auto& j) { map(j)["regions"][0]["targets"] = {{"shift", "a lot"}}; },
       "/meshes/0/extras/wrinkleMap/regions/0/targets/shift: gain must be a number"},
      {[&](auto& j) { map(j)["regions"][0]["targets"] = {1, 2}; },
       "/meshes/0/extras/wrinkleMap/regions/0/targets: must be an object of target name: gain"},
      {[&](auto& j) { map(j)["regions"][0]["mask"] = -1; }, "/meshes/0/extras/wrinkleMap/regions/0/mask: must be an accessor index"},
      {[&](auto& j) { map(j)["regions"][0]["mask"] = 999; }, "accessor 999 does not exist"},
      {[&](auto& j) { map(j)["regions"][0]["mask"] = 0; }, "expected 1 for /meshes/0/extras/wrinkleMap/regions/0/mask"},
      {[&](nlohmann::json& j) { j["accessors"].back()["count"] = 3; }, "/meshes/0/extras/wrinkleMap/regions/0/mask: 3 elements, but the mesh has 4 vertices"},
      {[&](auto& j) { map(j)["regions"] = std::vector<int>(257, 0); },  // counted before any is read
       "/meshes/0/extras/wrinkleMap/regions: 257 regions, at most 256"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string e = error(editJson(glb, cases[i].edit));
    EXPECT_NE(e.find("bad.glb"), std::string::npos) << "case " << i << ": " << e;
    EXPECT_NE(e.find(cases[i].expect), std::string::npos) << "case " << i << ": " << e;
  }
  const std::string e = error(editJson(panelGlb({}), [](auto& j) { addWrinkleMap(j, "AAAAAAAAAD8AAMA/AACAPg=="); }));
  EXPECT_NE(e.find("/meshes/0/extras/wrinkleMap/regions/0/mask: weight 1.500000 at vertex 2 is outside [0, 1]"),
            std::string::npos)
      << e;
}

TEST(GltfLoader, FuzzedCopiesNeverCrash) {
  PanelScene s;
  s.sparse = true;
  const auto glb = panelGlb(s);
  // Every truncation point, then random byte corruptions; all must load or fail cleanly.
  for (std::size_t n = 0; n < glb.size(); n += 7) {
    std::vector<std::uint8_t> cut(glb.begin(), glb.begin() + std::ptrdiff_t(n));
    auto r = loadModelFromMemory(cut, "cut.glb", ".");
    EXPECT_TRUE(std::holds_alternative<std::string>(r)) << "a " << n << "-byte prefix loaded";
  }
  std::mt19937 rng(12345);
  int failures = 0;
  for (int k = 0; k < 300; ++k) {
    auto bytes = glb;
    const int flips = 1 + int(rng() % 4);
    for (int f = 0; f < flips; ++f) bytes[rng() % bytes.size()] = std::uint8_t(rng());
    auto r = loadModelFromMemory(bytes, "fuzz.glb", ".");
    if (auto* e = std::get_if<std::string>(&r)) {
      ++failures;
      EXPECT_EQ(e->rfind("fuzz.glb: ", 0), 0u) << *e;
    }
  }
  EXPECT_GT(failures, 0);
}

}  // namespace
}  // namespace facsrig::test
