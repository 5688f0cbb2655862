#include "test_glb.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <glm/common.hpp>
#include <filesystem>
#include <fstream>

namespace facsrig::test {

using nlohmann::json;

GlbBuilder::GlbBuilder() {
  j_ = {{"asset", {{"version", "2.0"}, {"generator", "facsrig tests"}}},
        {"buffers", json::array()},
        {"bufferViews", json::array()},
        {"accessors", json::array()}};
}

int GlbBuilder::bufferView(const void* data, std::size_t bytes) {
  while (bin_.size() % 4) bin_.push_back(0);
  const std::size_t offset = bin_.size();
  bin_.resize(offset + bytes);
  if (bytes) std::memcpy(bin_.data() + offset, data, bytes);
  j_["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}});
  return int(j_["bufferViews"].size() - 1);
}

int GlbBuilder::vec3Accessor(const std::vector<glm::vec3>& v, bool withBounds) {
  const int bv = bufferView(v.data(), v.size() * sizeof(glm::vec3));
  json a = {{"bufferView", bv}, {"componentType", 5126}, {"count", v.size()}, {"type", "VEC3"}};
  if (withBounds && !v.empty()) {
    glm::vec3 lo = v[0], hi = v[0];
    for (const auto& p : v) lo = glm::min(lo, p), hi = glm::max(hi, p);
    a["min"] = {lo.x, lo.y, lo.z};
    a["max"] = {hi.x, hi.y, hi.z};
  }
  j_["accessors"].push_back(a);
  return int(j_["accessors"].size() - 1);
}

int GlbBuilder::indexAccessor(const std::vector<std::uint32_t>& v) {
  const int bv = bufferView(v.data(), v.size() * 4);
  j_["accessors"].push_back({{"bufferView", bv}, {"componentType", 5125}, {"count", v.size()}, {"type", "SCALAR"}});
  return int(j_["accessors"].size() - 1);
}

int GlbBuilder::sparseVec3(std::size_t count, const std::vector<std::uint32_t>& indices,
                           const std::vector<glm::vec3>& values) {
  const int ib = bufferView(indices.data(), indices.size() * 4);
  const int vb = bufferView(values.data(), values.size() * sizeof(glm::vec3));
  j_["accessors"].push_back({{"componentType", 5126},
                             {"count", count},
                             {"type", "VEC3"},
                             {"sparse",
                              {{"count", indices.size()},
                               {"indices", {{"bufferView", ib}, {"componentType", 5125}}},
                               {"values", {{"bufferView", vb}}}}}});
  return int(j_["accessors"].size() - 1);
}

std::vector<std::uint8_t> GlbBuilder::build() const {
  json j = j_;
  std::vector<std::uint8_t> bin = bin_;
  while (bin.size() % 4) bin.push_back(0);
  j["buffers"] = json::array({{{"byteLength", bin.size()}}});
  std::string text = j.dump();
  while (text.size() % 4) text.push_back(' ');
  std::vector<std::uint8_t> out;
  out.reserve(28 + text.size() + bin.size());
  auto u32 = [&](std::uint32_t v) {
    for (int k = 0; k < 4; ++k) out.push_back(std::uint8_t(v >> (8 * k)));
  };
  const std::uint32_t total = std::uint32_t(12 + 8 + text.size() + 8 + bin.size());
  u32(0x46546C67);  // "glTF"
  u32(2);
  u32(total);
  u32(std::uint32_t(text.size()));
  u32(0x4E4F534A);
  out.insert(out.end(), text.begin(), text.end());
  u32(std::uint32_t(bin.size()));
  u32(0x004E4942);
  out.insert(out.end(), bin.begin(), bin.end());
  return out;
}

std::vector<std::uint8_t> panelGlb(const PanelScene& scene) {
  GlbBuilder b;
  const std::vector<glm::vec3> planeP{{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  const std::vector<glm::vec3> panelP{{kPanelMin.x, kPanelMin.y, kPanelMin.z},
                                      {kPanelMax.x, kPanelMin.y, kPanelMin.z},
                                      {kPanelMax.x, kPanelMax.y, kPanelMin.z},
                                      {kPanelMin.x, kPanelMax.y, kPanelMin.z}};
  const std::vector<glm::vec3> normals(4, glm::vec3(0, 0, 1));
  const std::vector<std::uint32_t> quad{0, 1, 2, 0, 2, 3};
  json prims = json::array();
  const int zero = b.sparseVec3(4, {0}, {glm::vec3(0.0f)});  // a target that moves nothing
  for (int part = scene.backPlane ? 0 : 1; part < 2; ++part) {
    const auto& pos = part == 0 ? planeP : panelP;
    json prim = {{"attributes", {{"POSITION", b.vec3Accessor(pos, true)}, {"NORMAL", b.vec3Accessor(normals, false)}}},
                 {"indices", b.indexAccessor(quad)},
                 {"material", part}};
    json targets = json::array();
    for (std::size_t t = 0; t < scene.targets.size(); ++t) {
      const glm::vec3 d = part == 1 && t < scene.panelMoves.size() ? scene.panelMoves[t] : glm::vec3(0.0f);
      int acc = zero;
      if (d != glm::vec3(0.0f))
        acc = scene.sparse ? b.sparseVec3(4, {0, 1, 2, 3}, {d, d, d, d}) : b.vec3Accessor({d, d, d, d}, true);
      targets.push_back({{"POSITION", acc}});
    }
    if (!scene.targets.empty()) prim["targets"] = targets;
    prims.push_back(prim);
  }
  json& j = b.doc();
  j["meshes"] = json::array({{{"name", "panel"}, {"primitives", prims}, {"extras", {{"targetNames", scene.targets}}}}});
  j["materials"] = json::array(
      {{{"name", "backdrop"}, {"pbrMetallicRoughness", {{"baseColorFactor", {0.05, 0.1, 0.3, 1.0}}, {"metallicFactor", 0.0}}}},
       {{"name", "panel"}, {"pbrMetallicRoughness", {{"baseColorFactor", {0.9, 0.9, 0.9, 1.0}}, {"metallicFactor", 0.0}}}}});
  j["nodes"] = json::array({{{"name", "root"}, {"children", {1}}}, {{"name", "head"}, {"mesh", 0}}});
  if (!scene.backPlane) {
    j["nodes"][0]["children"].push_back(2);
    j["nodes"].push_back({{"name", "frame"}});
  }
  j["scenes"] = json::array({{{"nodes", {0}}}});
  j["scene"] = 0;
  return b.build();
}

void skinnedBar(GlbBuilder& b, const SkinnedBar& bar) {
  std::vector<glm::vec3> pos, nrm;
  std::vector<std::uint16_t> joints;
  std::vector<float> weights;
  for (int row = 0; row < 5; ++row) {
    const float y = -0.5f + 0.25f * float(row);
    const float tip = row < 2 ? 0.0f : row == 2 ? 0.5f : row == 4 ? bar.topWeight : 1.0f;
    const float root = row < 2 ? 1.0f : row == 2 ? 0.5f : 0.0f;
    for (const float x : {-0.1f, 0.1f}) {
      pos.emplace_back(x, y, 0.05f);
      nrm.emplace_back(0.0f, 0.0f, 1.0f);
      joints.insert(joints.end(), {0, 1, 0, 0});
      weights.insert(weights.end(), {root, tip, 0.0f, 0.0f});
    }
  }
  std::vector<std::uint32_t> tri;
  for (std::uint32_t r = 0; r < 4; ++r) {
    const std::uint32_t a = 2 * r, c = a + 2;
    tri.insert(tri.end(), {a, a + 1, c + 1, a, c + 1, c});
  }
  json& j = b.doc();
  const int jv = b.bufferView(joints.data(), joints.size() * 2);
  j["accessors"].push_back({{"bufferView", jv}, {"componentType", 5123}, {"count", pos.size()}, {"type", "VEC4"}});
  const int ja = int(j["accessors"].size() - 1);
  const int wv = b.bufferView(weights.data(), weights.size() * 4);
  j["accessors"].push_back({{"bufferView", wv}, {"componentType", 5126}, {"count", pos.size()}, {"type", "VEC4"}});
  const int wa = int(j["accessors"].size() - 1);
  // Inverse bind matrices (column-major): root's world at bind is a move to
  // y = -0.5, tip's the identity.
  const float ibm[32] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0.5f, 0, 1, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  const int iv = b.bufferView(ibm, sizeof ibm);
  j["accessors"].push_back({{"bufferView", iv}, {"componentType", 5126}, {"count", 2}, {"type", "MAT4"}});
  const int ia = int(j["accessors"].size() - 1);
  j["meshes"] = json::array({{{"name", "bar"},
                              {"primitives", json::array({{{"attributes",
                                                            {{"POSITION", b.vec3Accessor(pos, true)},
                                                             {"NORMAL", b.vec3Accessor(nrm, false)},
                                                             {"JOINTS_0", ja},
                                                             {"WEIGHTS_0", wa}}},
                                                           {"indices", b.indexAccessor(tri)},
                                                           {"material", 0}}})}}});
  j["materials"] = json::array(
      {{{"name", "bar"}, {"pbrMetallicRoughness", {{"baseColorFactor", {0.9, 0.9, 0.9, 1.0}}, {"metallicFactor", 0.0}}}}});
  j["nodes"] = json::array({{{"name", "root"}, {"translation", {0.0, -0.5, 0.0}}, {"children", {1}}},
                            {{"name", "tip"}, {"translation", {0.0, 0.5, 0.0}}},
                            {{"name", "bar"}, {"mesh", 0}, {"skin", 0},
                             {"translation", {bar.barOffset.x, bar.barOffset.y, bar.barOffset.z}}}});
  j["skins"] = json::array({{{"name", "bones"}, {"joints", {0, 1}}, {"inverseBindMatrices", ia}}});
  j["scenes"] = json::array({{{"nodes", {0, 2}}}});
  j["scene"] = 0;
}

const std::vector<std::string>& arkitNames() {
  static const std::vector<std::string> names{
      "eyeBlinkLeft", "eyeLookDownLeft", "eyeLookInLeft", "eyeLookOutLeft", "eyeLookUpLeft", "eyeSquintLeft",
      "eyeWideLeft", "eyeBlinkRight", "eyeLookDownRight", "eyeLookInRight", "eyeLookOutRight", "eyeLookUpRight",
      "eyeSquintRight", "eyeWideRight", "jawForward", "jawLeft", "jawRight", "jawOpen", "mouthClose", "mouthFunnel",
      "mouthPucker", "mouthLeft", "mouthRight", "mouthSmileLeft", "mouthSmileRight", "mouthFrownLeft",
      "mouthFrownRight", "mouthDimpleLeft", "mouthDimpleRight", "mouthStretchLeft", "mouthStretchRight",
      "mouthRollLower", "mouthRollUpper", "mouthShrugLower", "mouthShrugUpper", "mouthPressLeft", "mouthPressRight",
      "mouthLowerDownLeft", "mouthLowerDownRight", "mouthUpperUpLeft", "mouthUpperUpRight", "browDownLeft",
      "browDownRight", "browInnerUp", "browOuterUpLeft", "browOuterUpRight", "cheekPuff", "cheekSquintLeft",
      "cheekSquintRight", "noseSneerLeft", "noseSneerRight", "tongueOut"};
  return names;
}

std::string spell(const std::string& apple, ArkitSpelling s) {
  std::string n = apple;
  if (s == ArkitSpelling::Ict) {
    auto ends = [&](const std::string& x) { return n.size() > x.size() && n.compare(n.size() - x.size(), x.size(), x) == 0; };
    if (ends("Left")) n = n.substr(0, n.size() - 4) + "_L";
    else if (ends("Right")) n = n.substr(0, n.size() - 5) + "_R";
  } else if (s == ArkitSpelling::LiveLinkFace) {
    n[0] = char(std::toupper(static_cast<unsigned char>(n[0])));
  }
  return n;
}

bool writeFile(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  return bool(out);
}

// mkdtemp, not the process id: a reused id found a directory left by an
// earlier run (frames in it made a "first" render refuse to overwrite them).
// Removed when the test process exits.
std::string tempDir() {
  struct Dir {
    std::string path;
    Dir() {
      std::string tmpl = (std::filesystem::temp_directory_path() / "facsrig-render-test-XXXXXX").string();
      if (!mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp " + tmpl + ": " + std::strerror(errno));
      path = tmpl;
    }
    ~Dir() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static const Dir dir;
  return dir.path;
}

}  // namespace facsrig::test
