#include "mh_data.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

namespace facegen {
namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& file, const std::string& path, const std::string& msg) {
  throw InputError(file + ": " + path + ": " + msg);
}

const json& member(const json& j, const char* key, const std::string& file) {
  if (!j.is_object()) fail(file, "/", "expected a JSON object");
  auto it = j.find(key);
  if (it == j.end()) fail(file, std::string("/") + key, "missing");
  return *it;
}

std::vector<double> numbers(const json& j, const char* key, const std::string& file,
                            std::size_t multiple) {
  const json& a = member(j, key, file);
  const std::string path = std::string("/") + key;
  if (!a.is_array()) fail(file, path, "expected an array of numbers");
  if (a.size() % multiple != 0)
    fail(file, path, "length " + std::to_string(a.size()) + " is not a multiple of " +
                         std::to_string(multiple));
  std::vector<double> out;
  out.reserve(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!a[i].is_number()) fail(file, path + "/" + std::to_string(i), "expected a number");
    double v = a[i].get<double>();
    if (!std::isfinite(v)) fail(file, path + "/" + std::to_string(i), "not a finite number");
    out.push_back(v);
  }
  return out;
}

// three.js 3.1 faces: type word, then vertex indices, optional material, optional uv indices.
std::vector<Quad> parseFaces(const json& j, const std::string& file, std::size_t nVerts,
                             std::size_t nUv) {
  const std::vector<double> f = numbers(j, "faces", file, 1);
  std::vector<Quad> out;
  std::size_t i = 0;
  while (i < f.size()) {
    const std::string at = "/faces/" + std::to_string(i);
    const int type = static_cast<int>(f[i]);
    const bool quad = type & 1, hasMat = type & 2, faceUv = type & 4, vertUv = type & 8;
    if (type & ~(1 | 2 | 8)) fail(file, at, "unsupported face type " + std::to_string(type));
    (void)faceUv;
    const int n = quad ? 4 : 3;
    const std::size_t need = 1 + n + (hasMat ? 1 : 0) + (vertUv ? n : 0);
    if (i + need > f.size()) fail(file, at, "truncated face");
    Quad q;
    std::size_t k = i + 1;
    for (int c = 0; c < n; ++c) q.v[c] = static_cast<int>(f[k++]);
    if (!quad) q.v[3] = q.v[2];
    if (hasMat) q.material = static_cast<int>(f[k++]);
    for (int c = 0; c < 4; ++c) q.uv[c] = 0;
    if (vertUv) {
      for (int c = 0; c < n; ++c) q.uv[c] = static_cast<int>(f[k++]);
      if (!quad) q.uv[3] = q.uv[2];
    }
    for (int c = 0; c < 4; ++c) {
      if (q.v[c] < 0 || static_cast<std::size_t>(q.v[c]) >= nVerts)
        fail(file, at, "vertex index " + std::to_string(q.v[c]) + " out of range");
      if (vertUv && (q.uv[c] < 0 || static_cast<std::size_t>(q.uv[c]) >= nUv))
        fail(file, at, "uv index " + std::to_string(q.uv[c]) + " out of range");
    }
    out.push_back(q);
    i += need;
  }
  return out;
}

std::vector<glm::vec3> vec3s(const std::vector<double>& a) {
  std::vector<glm::vec3> out(a.size() / 3);
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = glm::vec3(float(a[3 * i]), float(a[3 * i + 1]), float(a[3 * i + 2]));
  return out;
}

std::vector<glm::vec2> uvSet(const json& j, const std::string& file) {
  const json& u = member(j, "uvs", file);
  if (!u.is_array() || u.empty() || !u[0].is_array()) fail(file, "/uvs", "expected [[u, v, ...]]");
  json wrap = json::object();
  wrap["uvs0"] = u[0];
  std::vector<double> a = numbers(wrap, "uvs0", file, 2);
  std::vector<glm::vec2> out(a.size() / 2);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = glm::vec2(float(a[2 * i]), float(a[2 * i + 1]));
  return out;
}

}  // namespace

json readJsonFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  try {
    return json::parse(ss.str());
  } catch (const json::parse_error& e) {
    throw InputError(path + ": not valid JSON at byte " + std::to_string(e.byte) + ": " + e.what());
  }
}

BaseMesh parseBaseMesh(const json& j, const std::string& file) {
  BaseMesh m;
  m.pos = vec3s(numbers(j, "vertices", file, 3));
  m.uv = uvSet(j, file);
  m.faces = parseFaces(j, file, m.pos.size(), m.uv.size());
  const json& mats = member(j, "materials", file);
  if (!mats.is_array()) fail(file, "/materials", "expected an array");
  for (std::size_t i = 0; i < mats.size(); ++i) {
    auto it = mats[i].find("DbgName");
    if (it == mats[i].end() || !it->is_string())
      fail(file, "/materials/" + std::to_string(i) + "/DbgName", "missing or not a string");
    m.materials.push_back(it->get<std::string>());
  }
  for (const Quad& q : m.faces)
    if (q.material < 0 || static_cast<std::size_t>(q.material) >= m.materials.size())
      fail(file, "/faces", "material index out of range");
  const json& per = member(j, "influencesPerVertex", file);
  if (!per.is_number_integer() || per.get<int>() != 4) fail(file, "/influencesPerVertex", "expected 4");
  std::vector<double> si = numbers(j, "skinIndices", file, 4);
  std::vector<double> sw = numbers(j, "skinWeights", file, 4);
  if (si.size() != 4 * m.pos.size()) fail(file, "/skinIndices", "expected 4 per vertex");
  if (sw.size() != 4 * m.pos.size()) fail(file, "/skinWeights", "expected 4 per vertex");
  const json& bones = member(j, "bones", file);
  if (!bones.is_array()) fail(file, "/bones", "expected an array");
  for (std::size_t i = 0; i < bones.size(); ++i) {
    const std::string at = "/bones/" + std::to_string(i);
    if (!bones[i].is_object() || !bones[i].contains("name") || !bones[i]["name"].is_string() ||
        !bones[i].contains("parent") || !bones[i]["parent"].is_number_integer())
      fail(file, at, "expected {name, parent}");
    std::string name = bones[i]["name"].get<std::string>();
    const std::string suffix = "____head";
    if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
      name.resize(name.size() - suffix.size());
    m.bones.push_back(name);
    int parent = bones[i]["parent"].get<int>();
    if (parent >= static_cast<int>(i)) fail(file, at + "/parent", "parent must precede its child");
    m.boneParent.push_back(parent);
  }
  m.skinIndex.resize(m.pos.size());
  m.skinWeight.resize(m.pos.size());
  for (std::size_t v = 0; v < m.pos.size(); ++v)
    for (int k = 0; k < 4; ++k) {
      int b = static_cast<int>(si[4 * v + k]);
      if (b < 0 || static_cast<std::size_t>(b) >= m.bones.size())
        fail(file, "/skinIndices/" + std::to_string(4 * v + k), "bone index out of range");
      m.skinIndex[v][k] = b;
      m.skinWeight[v][k] = static_cast<float>(sw[4 * v + k]);
    }
  const json& meta = member(j, "metadata", file);
  const json& jp = member(meta, "joint_pos_idxs", file + " (metadata)");
  if (!jp.is_object()) fail(file, "/metadata/joint_pos_idxs", "expected an object");
  for (auto it = jp.begin(); it != jp.end(); ++it) {
    std::vector<int> idx;
    if (!it.value().is_array() || it.value().empty())
      fail(file, "/metadata/joint_pos_idxs/" + it.key(), "expected a non-empty array");
    for (const auto& x : it.value()) {
      if (!x.is_number_integer() || x.get<long>() < 0 || static_cast<std::size_t>(x.get<long>()) >= m.pos.size())
        fail(file, "/metadata/joint_pos_idxs/" + it.key(), "bad vertex index");
      idx.push_back(x.get<int>());
    }
    m.jointVerts[it.key()] = idx;
  }
  return m;
}

Proxy parseProxy(const json& j, const std::string& file) {
  Proxy p;
  const json& refs = member(j, "ref_vIdxs", file);
  const json& ws = member(j, "weights", file);
  const json& offs = member(j, "offsets", file);
  if (!ws.is_array() || ws.size() != refs.size()) fail(file, "/weights", "expected one entry per ref_vIdxs entry");
  if (!offs.is_array() || offs.size() != refs.size()) fail(file, "/offsets", "expected one entry per ref_vIdxs entry");
  for (std::size_t i = 0; i < refs.size(); ++i) {
    auto triple = [&](const json& a, const char* what) {
      const std::string at = std::string("/") + what + "/" + std::to_string(i);
      if (!a.is_array() || a.size() != 3) fail(file, at, "expected 3 numbers");
      std::array<double, 3> o{};
      for (int k = 0; k < 3; ++k) {
        if (!a[k].is_number()) fail(file, at + "/" + std::to_string(k), "expected a number");
        o[k] = a[k].get<double>();
        if (!std::isfinite(o[k])) fail(file, at + "/" + std::to_string(k), "not finite");
      }
      return o;
    };
    auto rr = triple(refs[i], "ref_vIdxs");
    auto ww = triple(ws[i], "weights");
    auto oo = triple(offs[i], "offsets");
    p.ref.push_back({int(rr[0]), int(rr[1]), int(rr[2])});
    p.weight.push_back({float(ww[0]), float(ww[1]), float(ww[2])});
    p.offset.push_back(glm::vec3(float(oo[0]), float(oo[1]), float(oo[2])));
  }
  p.uv = uvSet(j, file);
  p.faces = parseFaces(j, file, p.ref.size(), p.uv.size());
  return p;
}

std::vector<glm::vec3> fitProxy(const Proxy& p, const BaseMesh& base, const std::string& file) {
  std::vector<glm::vec3> out(p.ref.size());
  for (std::size_t i = 0; i < p.ref.size(); ++i) {
    glm::vec3 v = p.offset[i];
    for (int k = 0; k < 3; ++k) {
      int r = p.ref[i][k];
      if (r < 0 || static_cast<std::size_t>(r) >= base.pos.size())
        fail(file, "/ref_vIdxs/" + std::to_string(i), "base vertex " + std::to_string(r) + " out of range");
      v += p.weight[i][k] * base.pos[r];
    }
    out[i] = v;
  }
  return out;
}

glm::vec3 jointPos(const BaseMesh& m, const std::string& name) {
  auto it = m.jointVerts.find(name);
  if (it == m.jointVerts.end()) throw InputError("base mesh: /metadata/joint_pos_idxs/" + name + ": missing");
  glm::vec3 s(0.0f);
  for (int v : it->second) s += m.pos[v];
  return s / float(it->second.size());
}

}  // namespace facegen
