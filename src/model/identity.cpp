#include "model/identity.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

namespace facsrig::model {

namespace {

std::uint32_t rd32(const std::vector<std::uint8_t>& b, std::size_t at) {
  std::uint32_t x = 0;
  for (int i = 0; i < 4; ++i) x |= std::uint32_t(b[at + std::size_t(i)]) << (8 * i);
  return x;
}

// splitmix64: a tiny generator with the same output everywhere (std's
// distributions are not specified bit for bit).
struct SplitMix {
  std::uint64_t s;
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  double uniform() { return (double(next() >> 11) + 0.5) * (1.0 / 9007199254740992.0); }  // (0, 1)
};

}  // namespace

std::variant<IdentityModes, std::string> parseIdentityModes(const std::vector<std::uint8_t>& b, const std::string& source) {
  auto fail = [&](std::size_t at, const std::string& why) { return source + ": byte " + std::to_string(at) + ": " + why; };
  if (b.size() < 24 || std::memcmp(b.data(), "FRIDENT1", 8) != 0) return fail(0, "not a facsrig identity file (FRIDENT1)");
  IdentityModes m;
  m.source = source;
  m.vertices = rd32(b, 8);
  const std::uint32_t modes = rd32(b, 12), render = rd32(b, 16);
  if (m.vertices == 0 || m.vertices > 10'000'000u || render > 20'000'000u || modes > 10'000u)
    return fail(8, "implausible counts");
  std::size_t at = 24;
  if (b.size() < at + std::size_t(render) * 4) return fail(at, "file ends inside the vertex map");
  m.topo.resize(render);
  for (std::uint32_t i = 0; i < render; ++i, at += 4) {
    m.topo[i] = rd32(b, at);
    if (m.topo[i] >= m.vertices) return fail(at, "vertex index out of range");
  }
  for (std::uint32_t k = 0; k < modes; ++k) {
    if (b.size() < at + 8) return fail(at, "file ends before mode " + std::to_string(k));
    const std::uint32_t bytes = rd32(b, at);
    if (bytes != 1 && bytes != 2) return fail(at, "mode " + std::to_string(k) + ": value size must be 1 or 2");
    float scale;
    const std::uint32_t sb = rd32(b, at + 4);
    std::memcpy(&scale, &sb, 4);
    if (!std::isfinite(scale)) return fail(at + 4, "mode " + std::to_string(k) + ": scale is not finite");
    at += 8;
    const std::size_t n = std::size_t(m.vertices) * 3;
    if (b.size() < at + n * bytes) return fail(at, "file ends inside mode " + std::to_string(k));
    std::vector<std::int16_t> q(n);
    for (std::size_t i = 0; i < n; ++i) {
      if (bytes == 1) q[i] = std::int16_t(std::int8_t(b[at + i]));
      else q[i] = std::int16_t(std::uint16_t(b[at + 2 * i]) | std::uint16_t(std::uint16_t(b[at + 2 * i + 1]) << 8));
    }
    at += n * bytes;
    at = (at + 3) & ~std::size_t(3);
    m.scale.push_back(scale);
    m.q.push_back(std::move(q));
  }
  return m;
}

std::variant<IdentityModes, std::string> loadIdentityModes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return path + ": cannot open file";
  std::vector<std::uint8_t> b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parseIdentityModes(b, path);
}

std::vector<float> drawIdentity(std::uint64_t index, std::size_t modes) {
  std::vector<float> w(modes, 0.0f);
  if (index == 0) return w;
  SplitMix g{index * 0x2545f4914f6cdd1dull};
  for (std::size_t k = 0; k < modes; k += 2) {
    // Box-Muller: two standard normals per pair of uniforms.
    const double r = std::sqrt(-2.0 * std::log(g.uniform())), a = 6.283185307179586 * g.uniform();
    w[k] = float(r * std::cos(a));
    if (k + 1 < modes) w[k + 1] = float(r * std::sin(a));
  }
  return w;
}

std::variant<std::vector<float>, std::string> parseIdentityCoefficients(const std::string& text, const std::string& source,
                                                                        std::size_t modes) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    return source + ": not JSON (byte " + std::to_string(e.byte) + ")";
  }
  if (!j.is_object()) return source + ": /: expected an object with \"identity_coefficients\"";
  auto it = j.find("identity_coefficients");
  if (it == j.end()) return source + ": /identity_coefficients: missing";
  if (!it->is_array()) return source + ": /identity_coefficients: expected an array of numbers";
  if (it->size() > modes)
    return source + ": /identity_coefficients: " + std::to_string(it->size()) + " coefficients, the head has " +
           std::to_string(modes) + " identity modes";
  std::vector<float> w(modes, 0.0f);
  for (std::size_t i = 0; i < it->size(); ++i) {
    const auto& v = (*it)[i];
    if (!v.is_number() || !std::isfinite(v.get<double>()) || std::abs(v.get<double>()) > 100.0)
      return source + ": /identity_coefficients/" + std::to_string(i) + ": expected a finite number within +-100";
    w[i] = v.get<float>();
  }
  return w;
}

std::variant<std::vector<float>, std::string> loadIdentityCoefficients(const std::string& path, std::size_t modes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return path + ": cannot open file";
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parseIdentityCoefficients(text, path, modes);
}

std::variant<IdentityBaker, std::string> IdentityBaker::create(const Model& model, IdentityModes modes) {
  if (model.meshes.empty() || model.meshes[0].streams.empty()) return model.source + ": no mesh for the identity modes";
  const VertexStream& s = model.meshes[0].streams[0];
  if (s.positions.size() != modes.topo.size())
    return modes.source + ": made for " + std::to_string(modes.topo.size()) + " vertices, " + model.source + " has " +
           std::to_string(s.positions.size());
  IdentityBaker b;
  b.generic_.assign(modes.vertices, glm::vec3(0.0f));
  for (std::size_t i = 0; i < s.positions.size(); ++i) b.generic_[modes.topo[i]] = s.positions[i];
  for (const Primitive& p : model.meshes[0].primitives) {
    if (p.stream != 0) continue;
    for (std::uint32_t v : p.indices) b.triangles_.push_back(modes.topo[v]);
  }
  // Closure maps: skin vertices (materials skin and lips) as candidates.
  std::vector<std::uint32_t> skin;
  {
    std::vector<bool> on(modes.vertices, false);
    for (const Primitive& p : model.meshes[0].primitives) {
      if (p.stream != 0 || p.material < 0) continue;
      const std::string& n = model.materials[std::size_t(p.material)].name;
      if (n != "skin" && n != "lips") continue;
      for (std::uint32_t v : p.indices) on[modes.topo[v]] = true;
    }
    for (std::uint32_t v = 0; v < on.size(); ++v)
      if (on[v]) skin.push_back(v);
  }
  const auto& names = model.meshes[0].targetNames;
  for (std::size_t t = 0; t < names.size() && t < s.targets.size() && !skin.empty(); ++t) {
    if (names[t].rfind("eyeBlink", 0) != 0) continue;
    Closure c;
    c.target = t;
    const MorphDelta& d = s.targets[t];
    c.delta = d.position;
    for (std::size_t k = 0; k < d.vertex.size(); ++k) {
      const glm::vec3 closed = s.positions[d.vertex[k]] + d.position[k];
      float best = 1e30f;
      std::uint32_t at = 0;
      for (std::uint32_t v : skin) {
        const glm::vec3 q = b.generic_[v] - closed;
        const float dd = glm::dot(q, q);
        if (dd < best) best = dd, at = v;
      }
      c.near.push_back(at);
    }
    b.closures_.push_back(std::move(c));
  }
  b.restPositions_ = s.positions;
  b.restNormals_ = s.normals;
  b.modes_ = std::move(modes);
  return b;
}

void IdentityBaker::apply(Model& model, const std::vector<float>& weights) const {
  VertexStream& s = model.meshes[0].streams[0];
  if (std::all_of(weights.begin(), weights.end(), [](float w) { return w == 0.0f; })) {
    s.positions = restPositions_;
    s.normals = restNormals_;
    for (const Closure& c : closures_) s.targets[c.target].position = c.delta;
    return;
  }
  std::vector<glm::vec3> p = generic_;
  for (std::size_t k = 0; k < modes_.modes() && k < weights.size(); ++k) {
    const float w = weights[k] * modes_.scale[k];
    if (w == 0.0f) continue;
    const std::int16_t* q = modes_.q[k].data();
    for (std::size_t v = 0; v < p.size(); ++v)
      p[v] += w * glm::vec3(float(q[3 * v]), float(q[3 * v + 1]), float(q[3 * v + 2]));
  }
  for (const Closure& c : closures_) {
    MorphDelta& d = s.targets[c.target];
    for (std::size_t k = 0; k < d.vertex.size(); ++k) {
      const std::uint32_t v = modes_.topo[d.vertex[k]];
      d.position[k] = c.delta[k] + (p[c.near[k]] - generic_[c.near[k]]) - (p[v] - generic_[v]);
    }
  }
  std::vector<glm::vec3> n(p.size(), glm::vec3(0.0f));
  for (std::size_t t = 0; t + 2 < triangles_.size(); t += 3) {
    const std::uint32_t a = triangles_[t], b = triangles_[t + 1], c = triangles_[t + 2];
    const glm::vec3 f = glm::cross(p[b] - p[a], p[c] - p[a]);
    n[a] += f, n[b] += f, n[c] += f;
  }
  for (std::size_t i = 0; i < s.positions.size(); ++i) {
    const std::uint32_t v = modes_.topo[i];
    s.positions[i] = p[v];
    const float len = glm::length(n[v]);
    if (len > 0.0f) s.normals[i] = n[v] / len;
  }
}

}  // namespace facsrig::model
