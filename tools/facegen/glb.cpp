#include "glb.hpp"

#include <cstring>

namespace facegen {

using nlohmann::json;

GlbBuilder::GlbBuilder() {
  j_ = json::object();
  j_["asset"] = {{"version", "2.0"}, {"generator", "facsrig facegen"}};
  j_["buffers"] = json::array();
  j_["bufferViews"] = json::array();
  j_["accessors"] = json::array();
}

int GlbBuilder::addView(const void* data, std::size_t bytes, int target, int stride) {
  while (bin_.size() % 4) bin_.push_back(0);
  json v = {{"buffer", 0}, {"byteOffset", bin_.size()}, {"byteLength", bytes}};
  if (target) v["target"] = target;
  if (stride) v["byteStride"] = stride;
  const auto* p = static_cast<const unsigned char*>(data);
  bin_.insert(bin_.end(), p, p + bytes);
  j_["bufferViews"].push_back(v);
  return static_cast<int>(j_["bufferViews"].size()) - 1;
}

namespace {
json minMax3(const std::vector<glm::vec3>& v) {
  glm::vec3 lo(0.0f), hi(0.0f);
  if (!v.empty()) lo = hi = v[0];
  for (const glm::vec3& x : v) { lo = glm::min(lo, x); hi = glm::max(hi, x); }
  return json{{"min", {lo.x, lo.y, lo.z}}, {"max", {hi.x, hi.y, hi.z}}};
}
}  // namespace

int GlbBuilder::addVec3(const std::vector<glm::vec3>& v, bool minmax) {
  int view = addView(v.data(), v.size() * sizeof(glm::vec3), 34962);
  json a = {{"bufferView", view}, {"componentType", 5126}, {"count", v.size()}, {"type", "VEC3"}};
  if (minmax) a.update(minMax3(v));
  j_["accessors"].push_back(a);
  return static_cast<int>(j_["accessors"].size()) - 1;
}

int GlbBuilder::addVec2(const std::vector<glm::vec2>& v) {
  int view = addView(v.data(), v.size() * sizeof(glm::vec2), 34962);
  j_["accessors"].push_back({{"bufferView", view}, {"componentType", 5126}, {"count", v.size()}, {"type", "VEC2"}});
  return static_cast<int>(j_["accessors"].size()) - 1;
}

int GlbBuilder::addVec4(const std::vector<glm::vec4>& v) {
  int view = addView(v.data(), v.size() * sizeof(glm::vec4), 34962);
  j_["accessors"].push_back({{"bufferView", view}, {"componentType", 5126}, {"count", v.size()}, {"type", "VEC4"}});
  return static_cast<int>(j_["accessors"].size()) - 1;
}

int GlbBuilder::addIndices(const std::vector<unsigned>& idx) {
  int view = addView(idx.data(), idx.size() * sizeof(unsigned), 34963);
  j_["accessors"].push_back({{"bufferView", view}, {"componentType", 5125}, {"count", idx.size()}, {"type", "SCALAR"}});
  return static_cast<int>(j_["accessors"].size()) - 1;
}

int GlbBuilder::addSparseVec3(std::size_t count, const std::vector<unsigned>& idx,
                              const std::vector<glm::vec3>& val, bool minmax) {
  json a = {{"componentType", 5126}, {"count", count}, {"type", "VEC3"}};
  if (minmax) {
    std::vector<glm::vec3> all = val;
    if (idx.size() < count) all.push_back(glm::vec3(0.0f));  // the implicit zeros
    a.update(minMax3(all));
  }
  if (!idx.empty()) {
    int iv = addView(idx.data(), idx.size() * sizeof(unsigned));
    int vv = addView(val.data(), val.size() * sizeof(glm::vec3));
    a["sparse"] = {{"count", idx.size()},
                   {"indices", {{"bufferView", iv}, {"componentType", 5125}}},
                   {"values", {{"bufferView", vv}}}};
  }
  j_["accessors"].push_back(a);
  return static_cast<int>(j_["accessors"].size()) - 1;
}

int GlbBuilder::addSparseVec3(std::size_t count, int indexView, std::size_t n, const std::vector<glm::vec3>& val,
                              bool minmax) {
  json a = {{"componentType", 5126}, {"count", count}, {"type", "VEC3"}};
  if (minmax) {
    std::vector<glm::vec3> all = val;
    if (n < count) all.push_back(glm::vec3(0.0f));
    a.update(minMax3(all));
  }
  if (n > 0) {
    int vv = addView(val.data(), val.size() * sizeof(glm::vec3));
    a["sparse"] = {{"count", n},
                   {"indices", {{"bufferView", indexView}, {"componentType", 5125}}},
                   {"values", {{"bufferView", vv}}}};
  }
  j_["accessors"].push_back(a);
  return static_cast<int>(j_["accessors"].size()) - 1;
}

int GlbBuilder::addSparseScalar(std::size_t count, const std::vector<unsigned>& idx, const std::vector<float>& val) {
  json a = {{"componentType", 5126}, {"count", count}, {"type", "SCALAR"}};
  if (!idx.empty()) {
    const int iv = addView(idx.data(), idx.size() * sizeof(unsigned));
    const int vv = addView(val.data(), val.size() * sizeof(float));
    a["sparse"] = {{"count", idx.size()},
                   {"indices", {{"bufferView", iv}, {"componentType", 5125}}},
                   {"values", {{"bufferView", vv}}}};
  }
  j_["accessors"].push_back(a);
  return static_cast<int>(j_["accessors"].size()) - 1;
}

int GlbBuilder::addPng(const std::vector<unsigned char>& png) {
  int view = addView(png.data(), png.size());
  if (!j_.contains("images")) j_["images"] = json::array();
  j_["images"].push_back({{"bufferView", view}, {"mimeType", "image/png"}});
  return static_cast<int>(j_["images"].size()) - 1;
}

std::vector<unsigned char> GlbBuilder::finish() const {
  json j = j_;
  std::vector<unsigned char> bin = bin_;
  while (bin.size() % 4) bin.push_back(0);
  j["buffers"] = json::array({{{"byteLength", bin.size()}}});
  std::string txt = j.dump();
  while (txt.size() % 4) txt.push_back(' ');
  std::vector<unsigned char> out;
  auto u32 = [&](std::uint32_t x) {
    for (int i = 0; i < 4; ++i) out.push_back(static_cast<unsigned char>((x >> (8 * i)) & 0xff));
  };
  const std::uint32_t total = 12 + 8 + static_cast<std::uint32_t>(txt.size()) + 8 + static_cast<std::uint32_t>(bin.size());
  u32(0x46546C67);  // glTF
  u32(2);
  u32(total);
  u32(static_cast<std::uint32_t>(txt.size()));
  u32(0x4E4F534A);  // JSON
  out.insert(out.end(), txt.begin(), txt.end());
  u32(static_cast<std::uint32_t>(bin.size()));
  u32(0x004E4942);  // BIN
  out.insert(out.end(), bin.begin(), bin.end());
  return out;
}

bool splitGlb(const std::vector<unsigned char>& f, std::string& json, std::vector<unsigned char>& bin) {
  auto rd = [&](std::size_t o) {
    std::uint32_t x = 0;
    for (int i = 0; i < 4; ++i) x |= std::uint32_t(f[o + i]) << (8 * i);
    return x;
  };
  if (f.size() < 28 || rd(0) != 0x46546C67 || rd(4) != 2) return false;
  std::uint32_t jl = rd(12);
  if (rd(16) != 0x4E4F534A || 20 + jl + 8 > f.size()) return false;
  json.assign(reinterpret_cast<const char*>(f.data() + 20), jl);
  std::uint32_t bl = rd(20 + jl);
  if (rd(24 + jl) != 0x004E4942 || 28 + jl + bl > f.size()) return false;
  bin.assign(f.begin() + 28 + jl, f.begin() + 28 + jl + bl);
  return true;
}

}  // namespace facegen
