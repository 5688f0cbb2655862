#include "head.hpp"

#include <algorithm>
#include <functional>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

namespace facegen {

const char* partMaterial(Part p) {
  switch (p) {
    case kSkin: return "skin";
    case kLips: return "lips";
    case kBrows: return "brows";
    case kCavity: return "mouth_cavity";
    case kLashes: return "lashes";
    case kTeeth: return "teeth";
    case kTongue: return "tongue";
    default: return "?";
  }
}

int BoneTable::find(const std::string& n) const {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == n) return static_cast<int>(i);
  throw InputError("base mesh: /bones: no bone named " + n);
}

bool BoneTable::isDescendant(int b, int ancestor) const {
  for (int x = b; x >= 0; x = parent[x])
    if (x == ancestor) return true;
  return false;
}

namespace {

Weights normalise(std::map<int, float> acc) {
  Weights w;
  float sum = 0;
  for (auto& [b, x] : acc)
    if (x > 1e-6f) { w.emplace_back(b, x); sum += x; }
  if (sum <= 0) return w;
  for (auto& p : w) p.second /= sum;
  return w;
}

Weights mix(const std::vector<std::pair<const Weights*, float>>& parts) {
  std::map<int, float> acc;
  for (auto& [w, f] : parts)
    for (auto& [b, x] : *w) acc[b] += f * x;
  return normalise(acc);
}

Weights baseWeights(const BaseMesh& m, int v) {
  std::map<int, float> acc;
  for (int k = 0; k < 4; ++k) acc[m.skinIndex[v][k]] += m.skinWeight[v][k];
  return normalise(acc);
}

std::set<int> groupVerts(const BaseMesh& m, const std::string& group) {
  int mi = -1;
  for (std::size_t i = 0; i < m.materials.size(); ++i)
    if (m.materials[i] == group) mi = static_cast<int>(i);
  if (mi < 0) throw InputError("base mesh: /materials: no group named " + group);
  std::set<int> s;
  for (const Quad& q : m.faces)
    if (q.material == mi) s.insert(q.v.begin(), q.v.end());
  return s;
}

int groupIndex(const BaseMesh& m, const std::string& group) {
  for (std::size_t i = 0; i < m.materials.size(); ++i)
    if (m.materials[i] == group) return static_cast<int>(i);
  throw InputError("base mesh: /materials: no group named " + group);
}

// Append a proxy to the surface; weights interpolated from its reference vertices.
void addProxy(Surf& s, const HeadInput& in, const Proxy& p, const std::string& file, Part part,
              const std::set<int>* lowerGroup, int jawBone, int headBone) {
  std::vector<glm::vec3> pos = fitProxy(p, in.base, file);
  const int v0 = static_cast<int>(s.P.size());
  const int uv0 = static_cast<int>(s.UV.size());
  for (std::size_t i = 0; i < pos.size(); ++i) {
    s.P.push_back(pos[i]);
    s.vpart.push_back(part);
    int lower = 0;
    if (lowerGroup) {
      lower = lowerGroup->count(p.ref[i][0]) ? 1 : 0;
      s.W.push_back(Weights{{lower ? jawBone : headBone, 1.0f}});
    } else {
      Weights a = baseWeights(in.base, p.ref[i][0]);
      Weights b = baseWeights(in.base, p.ref[i][1]);
      Weights c = baseWeights(in.base, p.ref[i][2]);
      s.W.push_back(mix({{&a, std::abs(p.weight[i][0])}, {&b, std::abs(p.weight[i][1])}, {&c, std::abs(p.weight[i][2])}}));
    }
    s.lowerTeeth.push_back(lower);
  }
  if (lowerGroup) {
    // Lower or upper teeth per connected piece (each tooth), by its centre against the
    // midpoint of MakeHuman's upper and lower teeth helpers.
    std::vector<int> comp(pos.size());
    for (std::size_t i = 0; i < comp.size(); ++i) comp[i] = static_cast<int>(i);
    std::function<int(int)> root = [&](int x) { return comp[x] == x ? x : comp[x] = root(comp[x]); };
    for (const Quad& q : p.faces)
      for (int c = 1; c < 4; ++c) comp[root(q.v[c])] = root(q.v[0]);
    // Score: share of a vertex's reference vertices on MakeHuman's lower-teeth helper;
    // each tooth by its mean, the gums (one large piece) per vertex.
    std::vector<float> score(pos.size());
    for (std::size_t i = 0; i < pos.size(); ++i)
      for (int k = 0; k < 3; ++k) score[i] += lowerGroup->count(p.ref[i][k]) ? 1.0f / 3.0f : 0.0f;
    // Each tooth is one piece, the gums one large piece. Teeth split into the lower and
    // upper halves of their centres (sorted by height); gum vertices by that height.
    std::map<int, std::pair<float, int>> piece;
    for (std::size_t i = 0; i < pos.size(); ++i) {
      auto& c = piece[root(static_cast<int>(i))];
      c.first += pos[i].y;
      c.second += 1;
    }
    std::vector<float> centres;
    for (auto& [r, c] : piece)
      if (c.second <= 400) centres.push_back(c.first / float(c.second));
    if (centres.size() < 2) throw InputError(file + ": /faces: expected separate teeth");
    std::sort(centres.begin(), centres.end());
    const std::size_t half = centres.size() / 2;
    const float split = 0.5f * (centres[half - 1] + centres[half]);
    for (std::size_t i = 0; i < pos.size(); ++i) {
      auto& c = piece[root(static_cast<int>(i))];
      const float y = c.second > 400 ? pos[i].y : c.first / float(c.second);
      const int lower = y < split ? 1 : 0;
      s.lowerTeeth[v0 + i] = lower;
      s.W[v0 + i] = Weights{{lower ? jawBone : headBone, 1.0f}};
    }
  }
  for (const glm::vec2& u : p.uv) s.UV.push_back(u);
  for (const Quad& q : p.faces) {
    // Gum faces joining the upper and the lower jaw would stretch open with the jaw.
    if (lowerGroup && (s.lowerTeeth[v0 + q.v[0]] != s.lowerTeeth[v0 + q.v[1]] ||
                       s.lowerTeeth[v0 + q.v[0]] != s.lowerTeeth[v0 + q.v[2]] ||
                       s.lowerTeeth[v0 + q.v[0]] != s.lowerTeeth[v0 + q.v[3]]))
      continue;
    Surf::Face f;
    for (int c = 0; c < 4; ++c) {
      f.v[c] = v0 + q.v[c];
      f.uv[c] = uv0 + q.uv[c];
    }
    f.part = part;
    s.F.push_back(f);
  }
}

void addLashes(Head& h, const BaseMesh& m) {
  Surf& s = h.surf;
  const glm::vec3 eye = jointPos(m, "eye.L____head");
  const int lid = h.bones.find("orbicularis03.L");
  auto wOf = [&](int v) {
    float w = 0;
    for (auto& [b, x] : s.W[v])
      if (b == lid) w += x;
    return w;
  };
  const float kPiF = 3.14159265f;
  // Margin: per 3-degree azimuth bin the upper-lid vertex of lowest elevation.
  std::vector<int> roots;
  for (int a = -48; a <= 54; a += 3) {
    const float az = a * kPiF / 180.0f;
    int best = -1;
    float bestEl = 1e9f;
    for (std::size_t v = 0; v < s.P.size(); ++v) {
      if (s.vpart[v] != kSkin || wOf(static_cast<int>(v)) < 0.5f) continue;
      glm::vec3 d = s.P[v] - eye;
      float r = glm::length(d);
      if (d.z <= 0 || r > 0.22f) continue;
      float vaz = std::atan2(d.x, d.z), el = std::asin(d.y / r);
      if (std::abs(vaz - az) > 2.0f * kPiF / 180.0f) continue;
      if (el < bestEl) { bestEl = el; best = static_cast<int>(v); }
    }
    if (best >= 0 && (roots.empty() || roots.back() != best)) roots.push_back(best);
  }
  if (roots.size() < 4) throw InputError("base mesh: could not find the upper eyelid margin for the lashes");
  struct Strand { glm::vec3 p[4]; glm::vec3 side; Weights w; };
  std::vector<Strand> strands;
  for (std::size_t i = 0; i + 1 < roots.size(); ++i)
    for (int k = 0; k < 4; ++k) {
      const float f = k / 4.0f;
      glm::vec3 p0 = glm::mix(s.P[roots[i]], s.P[roots[i + 1]], f);
      glm::vec3 radial = glm::normalize(p0 - eye);
      glm::vec3 along = glm::normalize(s.P[roots[i + 1]] - s.P[roots[i]]);
      const float t = float(i + f) / float(roots.size() - 1);  // 0 nasal ... 1 temporal
      const float len = 0.035f + 0.03f * std::sin(kPiF * std::min(1.0f, t * 1.15f));
      glm::vec3 dir = glm::normalize(radial * 0.7f + glm::vec3(0.0f, 0.35f, 0.6f) + glm::vec3(0.3f * (t - 0.4f), 0.0f, 0.0f));
      const float jitter = (static_cast<int>((i * 7 + static_cast<std::size_t>(k) * 3) % 5) - 2) * 0.004f;
      Strand st;
      for (int j = 0; j < 4; ++j) {
        float u = j / 3.0f;
        st.p[j] = p0 + radial * 0.003f + len * (u * dir + u * u * glm::vec3(0.0f, 0.45f + jitter * 10.0f, -0.2f));
      }
      st.side = along;
      st.w = mix({{&s.W[roots[i]], 1.0f - f}, {&s.W[roots[i + 1]], f}});
      strands.push_back(st);
    }
  const int uv = static_cast<int>(s.UV.size());
  s.UV.push_back(glm::vec2(0.0f));
  for (int side : {1, -1}) {
    for (const Strand& st : strands) {
      const int v0 = static_cast<int>(s.P.size());
      for (int j = 0; j < 4; ++j) {
        const float half = 0.0017f * (1.0f - 0.8f * j / 3.0f);
        for (int e : {-1, 1}) {
          glm::vec3 p = st.p[j] + st.side * (half * e);
          p.x *= side;
          s.P.push_back(p);
          Weights w = st.w;
          if (side < 0)  // the right lid's bones
            for (auto& [b, x] : w) {
              std::string n = h.bones.names[b];
              if (n.size() > 2 && n.compare(n.size() - 2, 2, ".L") == 0) b = h.bones.find(n.substr(0, n.size() - 2) + ".R");
            }
          std::sort(w.begin(), w.end());
          s.W.push_back(w);
          s.vpart.push_back(kLashes);
          s.lowerTeeth.push_back(0);
        }
      }
      for (int j = 0; j < 3; ++j) {
        Surf::Face f;
        int a = v0 + 2 * j, b = a + 1, c = a + 3, d = a + 2;
        f.v = side > 0 ? std::array<int, 4>{a, b, c, d} : std::array<int, 4>{b, a, d, c};
        f.uv = {uv, uv, uv, uv};
        f.part = kLashes;
        s.F.push_back(f);
      }
    }
  }
}

}  // namespace

Head buildHead(const HeadInput& in) {
  const BaseMesh& m = in.base;
  Head h;
  h.bones.names = m.bones;
  h.bones.parent = m.boneParent;
  const int jawBone = h.bones.find("jaw");
  const int headBone = h.bones.find("head");
  h.atlas = jointPos(m, "head____head");
  h.neckCutY = 5.9f;

  Surf& s = h.surf;
  // Skin: the body group above the neck cut.
  const int body = groupIndex(m, "body");
  std::vector<int> map(m.pos.size(), -1);
  std::map<int, int> uvMap;
  auto addVert = [&](int v, Part part) {
    if (map[v] >= 0) return map[v];
    map[v] = static_cast<int>(s.P.size());
    s.P.push_back(m.pos[v]);
    s.W.push_back(baseWeights(m, v));
    s.vpart.push_back(part);
    s.lowerTeeth.push_back(0);
    return map[v];
  };
  auto addUv = [&](int u) {
    auto it = uvMap.find(u);
    if (it != uvMap.end()) return it->second;
    int id = static_cast<int>(s.UV.size());
    s.UV.push_back(m.uv[u]);
    uvMap[u] = id;
    return id;
  };
  for (const Quad& q : m.faces) {
    if (q.material != body) continue;
    bool keep = true;
    for (int c = 0; c < 4; ++c) keep = keep && m.pos[q.v[c]].y > h.neckCutY;
    if (!keep) continue;
    Surf::Face f;
    for (int c = 0; c < 4; ++c) {
      f.v[c] = addVert(q.v[c], kSkin);
      f.uv[c] = addUv(q.uv[c]);
    }
    s.F.push_back(f);
  }
  if (s.F.empty()) throw InputError(in.baseFile + ": /faces: no body faces above the neck cut");
  // Remap the head's uv island(s) to fill [0,1].
  glm::vec2 lo(1e9f), hi(-1e9f);
  for (const glm::vec2& u : s.UV) { lo = glm::min(lo, u); hi = glm::max(hi, u); }
  const glm::vec2 ext = hi - lo;
  const float sc = 0.98f / std::max(ext.x, ext.y);
  for (glm::vec2& u : s.UV) u = glm::vec2(0.01f) + (u - lo) * sc;

  // Clean neck cut: boundary vertices snapped down onto the lowest boundary height.
  {
    std::map<std::pair<int, int>, int> ec;
    for (const auto& f : s.F)
      for (int c = 0; c < 4; ++c) {
        int a = f.v[c], b = f.v[(c + 1) % 4];
        if (a != b) ec[{std::min(a, b), std::max(a, b)}]++;
      }
    std::set<int> bd;
    for (auto& [e, n] : ec)
      if (n == 1) { bd.insert(e.first); bd.insert(e.second); }
    float ymin = 1e9f;
    for (int v : bd) ymin = std::min(ymin, s.P[v].y);
    for (int v : bd) s.P[v].y = ymin;
    h.neckCutY = ymin;
  }

  // Eyelashes: strands grown from the upper lid margin (the package has no eyelash proxy;
  // MakeHuman's eyelash helpers are solid strips). Built for the left eye, mirrored.
  addLashes(h, m);
  const std::set<int> lowerGroup = groupVerts(m, "helper-lower-teeth");
  addProxy(s, in, in.teeth, in.teethFile, kTeeth, &lowerGroup, jawBone, headBone);
  addProxy(s, in, in.tongue, in.tongueFile, kTongue, nullptr, jawBone, headBone);

  // Eyes.
  {
    std::vector<glm::vec3> pos = fitProxy(in.eyes, m, in.eyesFile);
    h.eyeL.centre = jointPos(m, "eye.L____head");
    h.eyeR.centre = jointPos(m, "eye.R____head");
    for (Eye* e : {&h.eyeL, &h.eyeR}) {
      const bool left = e == &h.eyeL;
      std::vector<int> remap(pos.size(), -1);
      for (std::size_t i = 0; i < pos.size(); ++i)
        if ((pos[i].x > 0) == left) {
          remap[i] = static_cast<int>(e->P.size());
          e->P.push_back(pos[i]);
        }
      // Radii: the outer shell (cornea) and the inner ball (sclera + iris).
      float rmax = 0;
      for (const glm::vec3& p : e->P) rmax = std::max(rmax, glm::length(p - e->centre));
      std::vector<float> rad;
      for (const glm::vec3& p : e->P) rad.push_back(glm::length(p - e->centre));
      for (const Quad& q : in.eyes.faces) {
        if (remap[q.v[0]] < 0) continue;
        std::array<unsigned, 4> v{};
        bool outer = true;
        for (int c = 0; c < 4; ++c) {
          if (remap[q.v[c]] < 0) throw InputError(in.eyesFile + ": /faces: a face spans both eyes");
          v[c] = static_cast<unsigned>(remap[q.v[c]]);
          outer = outer && rad[v[c]] > 0.865f * rmax;
        }
        // HighPolyEyes has two layers: the ball (sclera, iris) and a slightly larger outer
        // shell bulging over the iris: the cornea.
        std::vector<unsigned>& dst = outer ? e->cornea : e->ball;
        dst.insert(dst.end(), {v[0], v[1], v[2]});
        if (q.v[2] != q.v[3]) dst.insert(dst.end(), {v[0], v[2], v[3]});
      }
    }
  }
  return h;
}

Surf subdivide(const Surf& s) {
  Surf o;
  o.P = s.P;
  o.W = s.W;
  o.vpart = s.vpart;
  o.lowerTeeth = s.lowerTeeth;
  o.UV = s.UV;
  std::map<std::pair<int, int>, int> edgeV;
  std::map<std::pair<int, int>, int> edgeUv;
  auto mid = [&](int a, int b) {
    std::pair<int, int> k{std::min(a, b), std::max(a, b)};
    auto it = edgeV.find(k);
    if (it != edgeV.end()) return it->second;
    int id = static_cast<int>(o.P.size());
    o.P.push_back(0.5f * (s.P[k.first] + s.P[k.second]));
    o.W.push_back(mix({{&s.W[k.first], 0.5f}, {&s.W[k.second], 0.5f}}));
    o.vpart.push_back(s.vpart[k.first]);
    o.lowerTeeth.push_back(s.lowerTeeth[k.first]);
    edgeV[k] = id;
    return id;
  };
  auto midUv = [&](int a, int b) {
    std::pair<int, int> k{std::min(a, b), std::max(a, b)};
    auto it = edgeUv.find(k);
    if (it != edgeUv.end()) return it->second;
    int id = static_cast<int>(o.UV.size());
    o.UV.push_back(0.5f * (s.UV[k.first] + s.UV[k.second]));
    edgeUv[k] = id;
    return id;
  };
  for (const Surf::Face& f : s.F) {
    if (f.part >= kLashes || f.v[2] == f.v[3]) {
      o.F.push_back(f);
      continue;
    }
    int e[4], eu[4];
    for (int c = 0; c < 4; ++c) {
      e[c] = mid(f.v[c], f.v[(c + 1) % 4]);
      eu[c] = midUv(f.uv[c], f.uv[(c + 1) % 4]);
    }
    const int cv = static_cast<int>(o.P.size());
    o.P.push_back(0.25f * (s.P[f.v[0]] + s.P[f.v[1]] + s.P[f.v[2]] + s.P[f.v[3]]));
    o.W.push_back(mix({{&s.W[f.v[0]], 0.25f}, {&s.W[f.v[1]], 0.25f}, {&s.W[f.v[2]], 0.25f}, {&s.W[f.v[3]], 0.25f}}));
    o.vpart.push_back(s.vpart[f.v[0]]);
    o.lowerTeeth.push_back(0);
    const int cu = static_cast<int>(o.UV.size());
    o.UV.push_back(0.25f * (s.UV[f.uv[0]] + s.UV[f.uv[1]] + s.UV[f.uv[2]] + s.UV[f.uv[3]]));
    for (int c = 0; c < 4; ++c) {
      Surf::Face q;
      q.part = f.part;
      q.v = {f.v[c], e[c], cv, e[(c + 3) % 4]};
      q.uv = {f.uv[c], eu[c], cu, eu[(c + 3) % 4]};
      o.F.push_back(q);
    }
  }
  return o;
}

Flat flatten(const Surf& s) {
  Flat fl;
  fl.indices.resize(kPartCount);
  std::map<std::pair<int, int>, unsigned> key;
  auto vert = [&](int v, int uv) {
    auto it = key.find({v, uv});
    if (it != key.end()) return it->second;
    unsigned id = static_cast<unsigned>(fl.topo.size());
    fl.topo.push_back(v);
    fl.uv.push_back(s.UV[uv]);
    key[{v, uv}] = id;
    return id;
  };
  for (const Surf::Face& f : s.F) {
    unsigned q[4];
    for (int c = 0; c < 4; ++c) q[c] = vert(f.v[c], f.uv[c]);
    auto& dst = fl.indices[f.part];
    dst.insert(dst.end(), {q[0], q[1], q[2]});
    if (f.v[2] != f.v[3]) dst.insert(dst.end(), {q[0], q[2], q[3]});
  }
  return fl;
}

std::vector<glm::vec3> topoNormals(const Surf& s, const std::vector<glm::vec3>& P) {
  std::vector<glm::vec3> n(P.size(), glm::vec3(0.0f));
  for (const Surf::Face& f : s.F) {
    const int k = f.v[2] == f.v[3] ? 3 : 4;
    for (int c = 0; c < k; ++c) {
      int a = f.v[(c + k - 1) % k], b = f.v[c], d = f.v[(c + 1) % k];
      glm::vec3 cr = glm::cross(P[d] - P[b], P[a] - P[b]);
      n[b] += cr;
    }
  }
  for (glm::vec3& x : n) {
    float l = glm::length(x);
    x = l > 1e-20f ? x / l : glm::vec3(0, 0, 1);
  }
  return n;
}

std::vector<glm::vec4> tangents(const Flat& f, const std::vector<glm::vec3>& pos,
                                const std::vector<glm::vec3>& nrm) {
  const std::size_t n = pos.size();
  std::vector<glm::vec3> t(n, glm::vec3(0.0f)), b(n, glm::vec3(0.0f));
  for (const auto& idx : f.indices)
    for (std::size_t i = 0; i + 2 < idx.size(); i += 3) {
      unsigned a = idx[i], c = idx[i + 1], d = idx[i + 2];
      glm::vec3 e1 = pos[c] - pos[a], e2 = pos[d] - pos[a];
      glm::vec2 u1 = f.uv[c] - f.uv[a], u2 = f.uv[d] - f.uv[a];
      float det = u1.x * u2.y - u2.x * u1.y;
      if (std::abs(det) < 1e-12f) continue;
      float r = 1.0f / det;
      glm::vec3 sd = (e1 * u2.y - e2 * u1.y) * r;
      glm::vec3 td = (e2 * u1.x - e1 * u2.x) * r;
      for (unsigned v : {a, c, d}) { t[v] += sd; b[v] += td; }
    }
  std::vector<glm::vec4> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    glm::vec3 nn = nrm[i];
    glm::vec3 tt = t[i] - nn * glm::dot(nn, t[i]);
    if (glm::length(tt) < 1e-12f) {
      glm::vec3 ax = std::abs(nn.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
      tt = ax - nn * glm::dot(nn, ax);
    }
    tt = glm::normalize(tt);
    float w = glm::dot(glm::cross(nn, tt), b[i]) < 0.0f ? -1.0f : 1.0f;
    out[i] = glm::vec4(tt, w);
  }
  return out;
}

}  // namespace facegen
