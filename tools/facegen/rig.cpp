#include "rig.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>

#include <glm/gtc/matrix_transform.hpp>

namespace facegen {

namespace {
constexpr float kMm = 0.01f;  // one millimetre in decimetres
constexpr float kPi = 3.14159265358979f;
}  // namespace

float smoothstep(float e0, float e1, float x) {
  float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

glm::vec3 closeOnSphere(const glm::vec3& p, const glm::vec3& c, float dEl) {
  glm::vec3 d = p - c;
  float r = glm::length(d);
  if (r < 1e-9f) return p;
  float az = std::atan2(d.x, d.z);
  float el = std::asin(std::clamp(d.y / r, -1.0f, 1.0f)) + dEl;
  return c + r * glm::vec3(std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az));
}

std::vector<glm::vec3> skinPose(const Surf& s, const BoneTable& bones, const std::vector<glm::vec3>& heads,
                                const std::vector<BonePose>& pose) {
  const std::size_t nb = bones.names.size();
  std::vector<glm::mat4> local(nb, glm::mat4(1.0f)), world(nb, glm::mat4(1.0f));
  for (const BonePose& bp : pose) {
    glm::mat4 m = glm::translate(glm::mat4(1.0f), heads[bp.bone] + bp.translate);
    if (bp.degrees != 0.0f) m = glm::rotate(m, glm::radians(bp.degrees), glm::normalize(bp.axis));
    m = glm::translate(m, -heads[bp.bone]);
    local[bp.bone] = m * local[bp.bone];
  }
  for (std::size_t b = 0; b < nb; ++b)
    world[b] = bones.parent[b] >= 0 ? world[bones.parent[b]] * local[b] : local[b];
  std::vector<glm::vec3> out(s.P.size());
  for (std::size_t v = 0; v < s.P.size(); ++v) {
    glm::vec3 acc(0.0f);
    float sum = 0;
    for (auto& [b, w] : s.W[v]) {
      acc += w * glm::vec3(world[b] * glm::vec4(s.P[v], 1.0f));
      sum += w;
    }
    out[v] = sum > 0 ? acc / sum : s.P[v];
  }
  return out;
}

Landmarks findLandmarks(const Head& h) {
  Landmarks L;
  L.eye = h.eyeL.centre;
  float r = 0;
  for (const glm::vec3& p : h.eyeL.P) r = std::max(r, glm::length(p - L.eye));
  L.eyeRadius = r;
  const Surf& s = h.surf;
  // Front-most skin vertex near a given (x, y): the surface point of a landmark.
  auto surfaceAt = [&](float x, float y) {
    glm::vec3 best(x, y, -1e9f);
    float bestD = 1e9f;
    for (std::size_t v = 0; v < s.P.size(); ++v) {
      if (s.vpart[v] != kSkin) continue;
      const glm::vec3& p = s.P[v];
      float d = std::hypot(p.x - x, p.y - y);
      if (d < 0.04f && p.z > best.z - 0.0f) {
        if (p.z > best.z || d < bestD) { best = p; bestD = d; }
      }
    }
    return best;
  };
  L.browInner = surfaceAt(0.17f, 7.52f);
  L.browMid = surfaceAt(0.34f, 7.56f);
  L.browOuter = surfaceAt(0.52f, 7.45f);
  L.glabella = surfaceAt(0.0f, 7.45f);
  L.forehead = surfaceAt(0.0f, 7.95f);
  L.noseTip = surfaceAt(0.0f, 6.95f);
  L.noseWing = surfaceAt(0.16f, 6.88f);
  L.cheek = surfaceAt(0.42f, 6.98f);
  L.upperLip = surfaceAt(0.0f, 6.70f);
  L.lowerLip = surfaceAt(0.0f, 6.52f);
  L.chin = surfaceAt(0.0f, 6.25f);
  // Mouth corner: the lateral-most vertex of the lips' contact region.
  L.mouthCentre = glm::vec3(0.0f, 6.625f, 1.60f);
  L.mouthCorner = surfaceAt(0.23f, 6.63f);
  L.jawPivot = glm::vec3(0.0f, 6.885f, 0.641f);
  return L;
}

namespace {

struct Ctx {
  const Head* h = nullptr;
  const Surf* s = nullptr;
  std::vector<glm::vec3> N;  // rest normals
  std::vector<glm::vec3> heads;
  Landmarks L;
  int side = 1;  // +1 left (x > 0), -1 right
  // Per-vertex bone weights by name (with side suffix resolved).
  std::map<std::string, std::vector<float>> wcache;
  // Eyelid margins per side: elevation of upper/lower lid margins as a function of azimuth.
  struct Margin {
    std::vector<float> up, lo;  // sampled at az = -70 .. 70 degrees, step 1
    float at(const std::vector<float>& a, float az) const {
      float t = std::clamp((az * 180.0f / kPi + 70.0f), 0.0f, 140.0f);
      int i = std::min(139, static_cast<int>(t));
      float f = t - i;
      return a[i] * (1 - f) + a[i + 1] * f;
    }
  } margin[2];

  const std::vector<float>& w(const std::string& bone) {
    auto it = wcache.find(bone);
    if (it != wcache.end()) return it->second;
    int b = h->bones.find(bone);
    std::vector<float> out(s->P.size(), 0.0f);
    for (std::size_t v = 0; v < s->P.size(); ++v)
      for (auto& [bb, x] : s->W[v])
        if (bb == b) out[v] += x;
    return wcache[bone] = out;
  }
  std::string sb(const std::string& bone) const { return bone + (side > 0 ? ".L" : ".R"); }
  glm::vec3 m(glm::vec3 p) const { p.x *= side; return p; }  // mirror a left landmark
  float sideMask(const glm::vec3& p) const { return smoothstep(-0.04f, 0.04f, side * p.x); }
  std::size_t n() const { return s->P.size(); }
  bool skin(std::size_t v) const { return s->vpart[v] == kSkin; }
};

float gauss(const glm::vec3& p, const glm::vec3& c, const glm::vec3& r) {
  glm::vec3 q = (p - c) / r;
  return std::exp(-glm::dot(q, q));
}

glm::vec3 tangential(const glm::vec3& d, const glm::vec3& n, float keepNormal = 0.0f) {
  return d - (1.0f - keepNormal) * n * glm::dot(d, n);
}

using Field = std::vector<glm::vec3>;

Field zero(const Ctx& c) { return Field(c.n(), glm::vec3(0.0f)); }

void add(Field& a, const Field& b, float f = 1.0f) {
  for (std::size_t i = 0; i < a.size(); ++i) a[i] += f * b[i];
}

Field poseDelta(Ctx& c, const std::vector<BonePose>& pose) {
  std::vector<glm::vec3> q = skinPose(*c.s, c.h->bones, c.heads, pose);
  Field d(c.n());
  for (std::size_t v = 0; v < c.n(); ++v) d[v] = q[v] - c.s->P[v];
  return d;
}

// ---- eyelids -------------------------------------------------------------------------

void computeMargins(Ctx& c) {
  for (int si = 0; si < 2; ++si) {
    c.side = si == 0 ? 1 : -1;
    const glm::vec3 eye = c.m(c.L.eye);
    const auto& wu = c.w(c.sb("orbicularis03"));
    const auto& wl = c.w(c.sb("orbicularis04"));
    auto& M = c.margin[si];
    M.up.assign(141, 0.0f);
    M.lo.assign(141, 0.0f);
    for (int a = 0; a <= 140; ++a) {
      float az = (a - 70.0f) * kPi / 180.0f;
      float up = 1e9f, lo = -1e9f;
      for (float win = 2.0f; win < 40.0f && (up > 1e8f || lo < -1e8f); win *= 1.5f) {
        for (std::size_t v = 0; v < c.n(); ++v) {
          if (!c.skin(v)) continue;
          glm::vec3 d = c.s->P[v] - eye;
          if (d.z <= 0) continue;
          float r = glm::length(d);
          if (r > c.L.eyeRadius * 1.35f) continue;
          float vaz = std::atan2(d.x, d.z), el = std::asin(d.y / r);
          if (std::abs(vaz - az) > win * kPi / 180.0f) continue;
          if (wu[v] > 0.5f) up = std::min(up, el);
          if (wl[v] > 0.5f) lo = std::max(lo, el);
        }
      }
      M.up[a] = up < 1e8f ? up : 0.0f;
      M.lo[a] = lo > -1e8f ? lo : 0.0f;
    }
  }
  c.side = 1;
}

// Move the upper lid by `fu` and the lower lid by `fl` of their way to the closing line
// (negative fu raises the upper lid). Vertices keep their distance from the eye centre.
Field lids(Ctx& c, float fu, float fl, float meetFrac = 0.22f) {
  Field d = zero(c);
  const int si = c.side > 0 ? 0 : 1;
  const glm::vec3 eye = c.m(c.L.eye);
  const auto& wu = c.w(c.sb("orbicularis03"));
  const auto& wl = c.w(c.sb("orbicularis04"));
  for (std::size_t v = 0; v < c.n(); ++v) {
    if (c.s->vpart[v] != kSkin && c.s->vpart[v] != kLashes) continue;
    const glm::vec3& p = c.s->P[v];
    if (glm::length(p - eye) > 0.6f) continue;
    glm::vec3 q = p - eye;
    float az = std::atan2(q.x, q.z);
    float up = c.margin[si].at(c.margin[si].up, az), lo = c.margin[si].at(c.margin[si].lo, az);
    float meet = lo + meetFrac * (up - lo);
    float gu = smoothstep(0.02f, 0.75f, wu[v]), gl = smoothstep(0.02f, 0.75f, wl[v]);
    // A small overlap (0.06 rad, under 1 mm) where the lids meet, so no sliver stays open.
    const float ov = 0.03f;
    float del = -gu * fu * (up - meet + ov) + gl * fl * (meet - lo + ov);
    if (del != 0.0f) d[v] = closeOnSphere(p, eye, del) - p;
  }
  return d;
}

// ---- building blocks --------------------------------------------------------------------

// A smooth displacement of skin near `centre` (radii r), `disp` in millimetres,
// slid along the surface unless keepNormal > 0.
Field blob(Ctx& c, glm::vec3 centre, glm::vec3 r, glm::vec3 dispMm, float keepNormal = 0.0f,
           bool lateral = true, bool skinOnly = true) {
  Field d = zero(c);
  for (std::size_t v = 0; v < c.n(); ++v) {
    if (skinOnly && !c.skin(v)) continue;
    const glm::vec3& p = c.s->P[v];
    float g = gauss(p, centre, r) * (lateral ? c.sideMask(p) : 1.0f);
    if (g < 1e-4f) continue;
    d[v] = tangential(dispMm * kMm * g, c.N[v], keepNormal);
  }
  return d;
}

// Normal push (bulge) in millimetres.
Field bulge(Ctx& c, glm::vec3 centre, glm::vec3 r, float mm, bool lateral = true) {
  Field d = zero(c);
  for (std::size_t v = 0; v < c.n(); ++v) {
    if (!c.skin(v)) continue;
    const glm::vec3& p = c.s->P[v];
    float g = gauss(p, centre, r) * (lateral ? c.sideMask(p) : 1.0f);
    if (g < 1e-4f) continue;
    d[v] = c.N[v] * (mm * kMm * g);
  }
  return d;
}

// Masks for the lips from the oris bones.
std::vector<float> upperLipMask(Ctx& c) {
  std::vector<float> m(c.n());
  const auto& a = c.w("oris05");
  const auto& b = c.w("oris03.L");
  const auto& d = c.w("oris03.R");
  for (std::size_t v = 0; v < c.n(); ++v) m[v] = c.skin(v) ? std::min(1.0f, a[v] + b[v] + d[v]) : 0.0f;
  return m;
}
std::vector<float> lowerLipMask(Ctx& c) {
  std::vector<float> m(c.n());
  const auto& a = c.w("oris01");
  const auto& b = c.w("oris07.L");
  const auto& d = c.w("oris07.R");
  for (std::size_t v = 0; v < c.n(); ++v) m[v] = c.skin(v) ? std::min(1.0f, a[v] + b[v] + d[v]) : 0.0f;
  return m;
}

// Lateral falloff around the mouth corner of the current side.
float cornerG(Ctx& c, const glm::vec3& p, float rx = 0.16f, float ry = 0.14f) {
  return gauss(p, c.m(c.L.mouthCorner), glm::vec3(rx, ry, 0.25f)) * c.sideMask(p);
}

// Displacement of the lip corner region (mm), lips and the surrounding skin.
Field corner(Ctx& c, glm::vec3 mm, float rx = 0.16f, float ry = 0.14f, float keepNormal = 0.3f) {
  Field d = zero(c);
  glm::vec3 dm = c.m(mm) * kMm;
  for (std::size_t v = 0; v < c.n(); ++v) {
    if (!c.skin(v)) continue;
    float g = cornerG(c, c.s->P[v], rx, ry);
    if (g < 1e-4f) continue;
    d[v] = tangential(dm * g, c.N[v], keepNormal);
  }
  return d;
}

// Scale the lips vertically toward their contact line (k > 0 presses, never crosses).
Field pressLips(Ctx& c, float k, float backMm, bool lateral, float narrowMm) {
  Field d = zero(c);
  auto up = upperLipMask(c), lo = lowerLipMask(c);
  const float yc = c.L.mouthCentre.y;
  for (std::size_t v = 0; v < c.n(); ++v) {
    float m = std::max(up[v], lo[v]);
    if (m <= 0) continue;
    const glm::vec3& p = c.s->P[v];
    float sm = lateral ? c.sideMask(p) : 1.0f;
    float g = m * sm * gauss(p, c.L.mouthCentre, glm::vec3(0.35f, 0.25f, 0.4f));
    glm::vec3 dd(0.0f);
    dd.y = -(p.y - yc) * k * g;
    dd.z = -backMm * kMm * g;
    dd.x = -narrowMm * kMm * g * std::clamp(p.x / 0.25f, -1.0f, 1.0f);
    d[v] = dd;
  }
  return d;
}

// ---- Action Units -------------------------------------------------------------------

Field au1(Ctx& c) {  // inner brow raiser
  Field d = zero(c);
  const auto& wu = c.w(c.sb("orbicularis03"));
  const auto& we = c.w(c.sb("eye"));
  const glm::vec3 bi = c.m(c.L.browInner);
  for (std::size_t v = 0; v < c.n(); ++v) {
    if (!c.skin(v)) continue;
    const glm::vec3& p = c.s->P[v];
    float lat = std::exp(-std::pow((c.side * p.x - 0.12f) / 0.2f, 2.0f)) * c.sideMask(p);
    float below = smoothstep(bi.y - 0.28f, bi.y - 0.02f, p.y);
    float above = 1.0f - 0.75f * smoothstep(bi.y + 0.05f, bi.y + 0.75f, p.y);
    float front = smoothstep(0.6f, 1.3f, p.z);
    float g = lat * below * above * front * (1.0f - std::min(1.0f, wu[v] + we[v]));
    if (g < 1e-4f) continue;
    d[v] = tangential(glm::vec3(-c.side * 0.8f, 9.5f, 0.0f) * kMm * g, c.N[v]);
  }
  return d;
}

Field au2(Ctx& c) {  // outer brow raiser
  Field d = zero(c);
  const auto& wu = c.w(c.sb("orbicularis03"));
  const auto& we = c.w(c.sb("eye"));
  const glm::vec3 bo = c.m(c.L.browOuter);
  for (std::size_t v = 0; v < c.n(); ++v) {
    if (!c.skin(v)) continue;
    const glm::vec3& p = c.s->P[v];
    float lat = std::exp(-std::pow((c.side * p.x - 0.5f) / 0.17f, 2.0f)) * c.sideMask(p);
    float below = smoothstep(bo.y - 0.3f, bo.y - 0.02f, p.y);
    float above = 1.0f - 0.75f * smoothstep(bo.y + 0.05f, bo.y + 0.7f, p.y);
    float front = smoothstep(0.4f, 1.1f, p.z);
    float g = lat * below * above * front * (1.0f - std::min(1.0f, wu[v] + we[v]));
    if (g < 1e-4f) continue;
    d[v] = tangential(glm::vec3(c.side * 0.6f, 8.5f, 0.0f) * kMm * g, c.N[v]);
  }
  return d;
}

Field au4(Ctx& c) {  // brow lowerer: down and together, bunching between the brows
  Field d = zero(c);
  const auto& wu = c.w(c.sb("orbicularis03"));
  const glm::vec3 bi = c.m(c.L.browInner);
  for (std::size_t v = 0; v < c.n(); ++v) {
    if (!c.skin(v)) continue;
    const glm::vec3& p = c.s->P[v];
    float lat = std::exp(-std::pow((c.side * p.x - 0.2f) / 0.25f, 2.0f)) * c.sideMask(p);
    float vert = std::exp(-std::pow((p.y - bi.y) / 0.22f, 2.0f));
    float front = smoothstep(0.8f, 1.4f, p.z);
    float g = lat * vert * front * (1.0f - 0.7f * std::min(1.0f, wu[v]));
    if (g < 1e-4f) continue;
    glm::vec3 mv(-c.side * 4.5f, -6.0f, 0.0f);
    d[v] = tangential(mv * kMm * g, c.N[v]);
  }
  add(d, bulge(c, c.m(glm::vec3(0.06f, c.L.browInner.y - 0.04f, c.L.browInner.z)), glm::vec3(0.08f, 0.1f, 0.2f), 1.2f));
  return d;
}

Field au5(Ctx& c) { return lids(c, -0.42f, 0.0f); }

Field au6(Ctx& c) {  // cheek raiser
  Field d = blob(c, c.m(c.L.cheek), glm::vec3(0.28f, 0.26f, 0.4f), glm::vec3(c.side * 0.8f, 5.0f, 0.0f));
  add(d, bulge(c, c.m(c.L.cheek + glm::vec3(0.0f, 0.05f, 0.0f)), glm::vec3(0.22f, 0.15f, 0.3f), 1.6f));
  add(d, lids(c, 0.08f, 0.3f));
  add(d, blob(c, c.m(c.L.browOuter), glm::vec3(0.15f, 0.12f, 0.3f), glm::vec3(0.0f, -1.2f, 0.0f)));
  return d;
}

Field au7(Ctx& c) {  // lid tightener: lower lid up and straight, upper slightly down
  Field d = lids(c, 0.15f, 0.5f);
  add(d, bulge(c, c.m(c.L.eye + glm::vec3(0.0f, -0.17f, 0.12f)), glm::vec3(0.14f, 0.05f, 0.2f), 0.8f));
  return d;
}

Field au9(Ctx& c) {  // nose wrinkler
  Field d = blob(c, c.m(glm::vec3(0.09f, 7.05f, c.L.noseWing.z + 0.1f)), glm::vec3(0.12f, 0.25f, 0.5f),
                 glm::vec3(0.0f, 3.5f, 0.0f));
  add(d, blob(c, c.m(c.L.noseWing), glm::vec3(0.1f, 0.1f, 0.3f), glm::vec3(c.side * 0.3f, 3.0f, 0.0f), 0.4f));
  add(d, blob(c, c.m(c.L.browInner + glm::vec3(-0.08f, -0.04f, 0.0f)), glm::vec3(0.14f, 0.1f, 0.3f),
              glm::vec3(-c.side * 1.0f, -2.5f, 0.0f)));
  Field ul = zero(c);
  auto up = upperLipMask(c);
  for (std::size_t v = 0; v < c.n(); ++v) {
    float g = up[v] * gauss(c.s->P[v], c.m(glm::vec3(0.08f, 6.7f, 1.6f)), glm::vec3(0.18f, 0.2f, 0.4f)) *
              c.sideMask(c.s->P[v]);
    ul[v] = glm::vec3(0.0f, 1.6f, 0.4f) * kMm * g;
  }
  add(d, ul);
  add(d, lids(c, 0.05f, 0.15f));
  return d;
}

Field upperLipUp(Ctx& c, float mm, float lateralX, float rx) {
  Field d = zero(c);
  auto up = upperLipMask(c);
  const auto& l6 = c.w(c.sb("levator06"));
  for (std::size_t v = 0; v < c.n(); ++v) {
    if (!c.skin(v)) continue;
    const glm::vec3& p = c.s->P[v];
    float m = std::min(1.0f, up[v] + 0.6f * l6[v]);
    float g = m * std::exp(-std::pow((c.side * p.x - lateralX) / rx, 2.0f)) * c.sideMask(p);
    if (g < 1e-4f) continue;
    d[v] = glm::vec3(0.0f, mm, 0.25f * mm) * kMm * g;
  }
  return d;
}

Field au10(Ctx& c) {
  Field d = upperLipUp(c, 3.5f, 0.1f, 0.16f);
  add(d, blob(c, c.m(c.L.noseWing + glm::vec3(0.1f, -0.05f, -0.05f)), glm::vec3(0.1f, 0.12f, 0.3f),
              glm::vec3(0.0f, 1.5f, 0.0f), 0.2f));
  return d;
}

Field au11(Ctx& c) {
  Field d = upperLipUp(c, 1.8f, 0.13f, 0.09f);
  add(d, blob(c, c.m(c.L.noseWing + glm::vec3(0.14f, -0.12f, -0.05f)), glm::vec3(0.1f, 0.14f, 0.3f),
              glm::vec3(c.side * 0.6f, 1.5f, 0.0f), 0.0f));
  add(d, bulge(c, c.m(c.L.noseWing + glm::vec3(0.2f, -0.1f, -0.1f)), glm::vec3(0.08f, 0.12f, 0.3f), 0.8f));
  return d;
}

Field au12(Ctx& c) {  // lip corner puller: up, out and back
  Field d = corner(c, glm::vec3(3.8f, 6.0f, -2.6f), 0.2f, 0.17f, 0.4f);
  add(d, blob(c, c.m(c.L.cheek + glm::vec3(0.0f, -0.15f, 0.0f)), glm::vec3(0.22f, 0.2f, 0.4f), glm::vec3(0.0f, 1.5f, 0.0f)));
  add(d, bulge(c, c.m(c.L.cheek + glm::vec3(-0.05f, -0.18f, 0.0f)), glm::vec3(0.16f, 0.12f, 0.3f), 0.9f));
  return d;
}

Field au13(Ctx& c) {  // sharp lip puller / cheek puffer
  Field d = corner(c, glm::vec3(1.0f, 4.5f, -0.5f), 0.1f, 0.12f, 0.4f);
  add(d, bulge(c, c.m(c.L.mouthCorner + glm::vec3(0.2f, 0.08f, -0.15f)), glm::vec3(0.2f, 0.18f, 0.3f), 2.2f));
  return d;
}

Field au14(Ctx& c) {  // dimpler: corners tightened inward and back, dimple lateral
  Field d = corner(c, glm::vec3(-1.6f, 0.6f, -2.0f), 0.14f, 0.12f, 0.3f);
  add(d, bulge(c, c.m(c.L.mouthCorner + glm::vec3(0.09f, 0.0f, -0.05f)), glm::vec3(0.05f, 0.06f, 0.2f), -1.4f));
  return d;
}

Field au15(Ctx& c) {  // lip corner depressor
  Field d = corner(c, glm::vec3(0.6f, -5.5f, -0.5f), 0.17f, 0.2f, 0.3f);
  add(d, blob(c, c.m(c.L.mouthCorner + glm::vec3(0.05f, -0.3f, -0.1f)), glm::vec3(0.15f, 0.2f, 0.3f), glm::vec3(0.0f, -1.2f, 0.0f)));
  return d;
}

Field au16(Ctx& c) {  // lower lip depressor: lower lip down and out
  Field d = zero(c);
  auto lo = lowerLipMask(c);
  for (std::size_t v = 0; v < c.n(); ++v) {
    const glm::vec3& p = c.s->P[v];
    float chin = c.skin(v) ? gauss(p, c.m(glm::vec3(0.1f, 6.4f, 1.5f)), glm::vec3(0.18f, 0.16f, 0.4f)) : 0.0f;
    float g = std::max(lo[v], 0.5f * chin) * std::exp(-std::pow((c.side * p.x - 0.08f) / 0.18f, 2.0f)) * c.sideMask(p);
    if (g < 1e-4f) continue;
    d[v] = glm::vec3(0.0f, -3.6f, 1.2f) * kMm * g;
  }
  return d;
}

Field au17(Ctx& c) {  // chin raiser
  Field d = blob(c, c.L.chin + glm::vec3(0.0f, 0.05f, 0.0f), glm::vec3(0.3f, 0.2f, 0.4f), glm::vec3(0.0f, 2.5f, 0.0f), 0.0f, false);
  add(d, bulge(c, c.L.chin + glm::vec3(0.0f, 0.03f, 0.0f), glm::vec3(0.18f, 0.14f, 0.3f), 1.5f, false));
  auto lo = lowerLipMask(c);
  auto up = upperLipMask(c);
  for (std::size_t v = 0; v < c.n(); ++v) {
    const glm::vec3& p = c.s->P[v];
    float g = gauss(p, c.L.mouthCentre, glm::vec3(0.28f, 0.3f, 0.5f));
    d[v] += (lo[v] * glm::vec3(0.0f, 1.0f, 2.4f) + up[v] * glm::vec3(0.0f, 1.0f, 0.8f)) * kMm * g;
  }
  return d;
}

Field au18(Ctx& c) {  // lip pucker: forward and narrowed
  Field d = zero(c);
  auto up = upperLipMask(c), lo = lowerLipMask(c);
  for (std::size_t v = 0; v < c.n(); ++v) {
    if (!c.skin(v)) continue;
    const glm::vec3& p = c.s->P[v];
    float g = gauss(p, c.L.mouthCentre, glm::vec3(0.36f, 0.3f, 0.4f)) * smoothstep(1.1f, 1.5f, p.z);
    float lip = std::max(up[v], lo[v]);
    float x = std::clamp(p.x / 0.3f, -1.0f, 1.0f);
    d[v] = glm::vec3(-x * 5.0f, 0.0f, 2.5f + 3.5f * lip) * kMm * g;
  }
  return d;
}

Field au20(Ctx& c) {  // lip stretcher
  Field d = corner(c, glm::vec3(6.0f, -1.0f, -1.2f), 0.2f, 0.12f, 0.3f);
  add(d, blob(c, c.m(glm::vec3(0.45f, 6.0f, 1.0f)), glm::vec3(0.3f, 0.4f, 0.5f), glm::vec3(c.side * 1.0f, -1.0f, 0.0f)));
  add(d, pressLips(c, 0.15f, 0.0f, true, 0.0f));
  return d;
}

Field au22(Ctx& c) {  // lip funneler
  Field d = zero(c);
  auto up = upperLipMask(c), lo = lowerLipMask(c);
  const float yc = c.L.mouthCentre.y;
  for (std::size_t v = 0; v < c.n(); ++v) {
    if (!c.skin(v)) continue;
    const glm::vec3& p = c.s->P[v];
    float g = gauss(p, c.L.mouthCentre, glm::vec3(0.3f, 0.25f, 0.4f)) * smoothstep(1.1f, 1.5f, p.z);
    float lip = std::max(up[v], lo[v]);
    float x = std::clamp(p.x / 0.3f, -1.0f, 1.0f);
    float sy = p.y > yc ? 1.0f : -1.0f;
    d[v] = glm::vec3(-x * 3.0f, sy * 1.6f * lip, 2.0f + 3.0f * lip) * kMm * g;
  }
  return d;
}

Field au23(Ctx& c) {  // lip tightener: red narrowed, lips tight
  Field d = pressLips(c, 0.45f, 1.0f, false, 1.2f);
  return d;
}

Field au24(Ctx& c) {  // lip pressor
  Field d = pressLips(c, 0.3f, 0.5f, false, 0.0f);
  add(d, blob(c, c.L.chin + glm::vec3(0.0f, 0.1f, 0.0f), glm::vec3(0.25f, 0.15f, 0.4f), glm::vec3(0.0f, 1.0f, 0.0f), 0.0f, false));
  return d;
}

Field au25(Ctx& c) {  // lips part
  Field d = zero(c);
  auto up = upperLipMask(c), lo = lowerLipMask(c);
  for (std::size_t v = 0; v < c.n(); ++v) {
    const glm::vec3& p = c.s->P[v];
    float g = std::exp(-std::pow(p.x / 0.2f, 2.0f));
    d[v] = (lo[v] * glm::vec3(0.0f, -3.2f, 0.3f) + up[v] * glm::vec3(0.0f, 1.3f, 0.2f)) * kMm * g;
  }
  return d;
}

BonePose jaw(Ctx& c, float deg) { return BonePose{c.h->bones.find("jaw"), {1, 0, 0}, deg, glm::vec3(0.0f)}; }

Field au26(Ctx& c) { return poseDelta(c, {jaw(c, 13.0f)}); }

Field au27(Ctx& c) {
  BonePose j = jaw(c, 24.0f);
  j.translate = glm::vec3(0.0f, -0.02f, -0.03f);
  Field d = poseDelta(c, {j});
  for (int s : {1, -1}) {
    c.side = s;
    add(d, corner(c, glm::vec3(-1.5f, -1.0f, -1.0f), 0.15f, 0.2f, 0.3f));
  }
  c.side = 1;
  return d;
}

Field au28(Ctx& c) {  // lip suck: both lips rolled in over the teeth
  Field d = pressLips(c, 0.5f, 2.4f, false, 0.5f);
  return d;
}

Field au38(Ctx& c) {
  return blob(c, c.m(c.L.noseWing + glm::vec3(0.01f, -0.02f, -0.02f)), glm::vec3(0.07f, 0.08f, 0.15f),
              glm::vec3(c.side * 1.6f, 0.3f, 0.0f), 0.5f);
}
Field au39(Ctx& c) {
  return blob(c, c.m(c.L.noseWing + glm::vec3(0.01f, -0.02f, -0.02f)), glm::vec3(0.07f, 0.08f, 0.15f),
              glm::vec3(-c.side * 1.0f, -0.2f, 0.0f), 0.5f);
}
Field au41(Ctx& c) { return lids(c, 0.4f, 0.0f); }
Field au42(Ctx& c) { return lids(c, 0.8f, 0.6f); }
Field au43(Ctx& c) { return lids(c, 1.0f, 1.0f); }
Field au44(Ctx& c) {
  Field d = lids(c, 0.3f, 0.6f);
  add(d, bulge(c, c.m(c.L.eye + glm::vec3(0.0f, -0.17f, 0.12f)), glm::vec3(0.14f, 0.05f, 0.2f), 1.0f));
  return d;
}
Field au46(Ctx& c) {
  Field d = lids(c, 1.0f, 1.0f);
  add(d, blob(c, c.m(c.L.cheek), glm::vec3(0.28f, 0.26f, 0.4f), glm::vec3(0.0f, 2.0f, 0.0f)));
  add(d, blob(c, c.m(c.L.browMid), glm::vec3(0.2f, 0.12f, 0.3f), glm::vec3(0.0f, -1.5f, 0.0f)));
  return d;
}
Field idleMouthUp(Ctx& c) { return corner(c, glm::vec3(0.8f, 2.0f, -0.6f), 0.15f, 0.13f, 0.4f); }
Field idleMouthDown(Ctx& c) { return corner(c, glm::vec3(0.2f, -1.8f, -0.2f), 0.15f, 0.15f, 0.4f); }
Field idleSquint(Ctx& c) { return lids(c, 0.12f, 0.25f); }

struct Def {
  const char* name;
  bool lateral;
  Field (*fn)(Ctx&);
};

const std::vector<Def>& defs() {
  static const std::vector<Def> d = {
      {"AU1", true, au1},   {"AU2", true, au2},   {"AU4", true, au4},   {"AU5", true, au5},
      {"AU6", true, au6},   {"AU7", true, au7},   {"AU9", true, au9},   {"AU10", true, au10},
      {"AU11", true, au11}, {"AU12", true, au12}, {"AU13", true, au13}, {"AU14", true, au14},
      {"AU15", true, au15}, {"AU16", true, au16}, {"AU17", false, au17}, {"AU18", false, au18},
      {"AU20", true, au20}, {"AU22", false, au22}, {"AU23", false, au23}, {"AU24", false, au24},
      {"AU25", false, au25}, {"AU26", false, au26}, {"AU27", false, au27}, {"AU28", false, au28},
      {"AU38", true, au38}, {"AU39", false, au39}, {"AU41", true, au41}, {"AU42", true, au42},
      {"AU43", true, au43}, {"AU44", true, au44}, {"AU45", false, nullptr}, {"AU46", true, au46},
      {"idle_mouth_up", true, idleMouthUp}, {"idle_mouth_down", true, idleMouthDown},
      {"idle_squint", true, idleSquint},
  };
  return d;
}

}  // namespace

std::vector<std::string> targetNames() {
  std::vector<std::string> out;
  for (const Def& d : defs()) {
    if (d.lateral) {
      out.push_back(std::string(d.name) + "_L");
      out.push_back(std::string(d.name) + "_R");
    } else {
      out.push_back(d.name);
    }
  }
  return out;
}

std::vector<int> mirrorMap(const std::vector<glm::vec3>& P, float tol) {
  // Grid of cells `tol` wide; a vertex's twin is the nearest vertex to (-x, y, z) within tol.
  std::map<std::array<long, 3>, std::vector<int>> grid;
  auto cell = [&](const glm::vec3& p) {
    return std::array<long, 3>{std::lround(std::floor(p.x / tol)), std::lround(std::floor(p.y / tol)),
                               std::lround(std::floor(p.z / tol))};
  };
  for (std::size_t i = 0; i < P.size(); ++i) grid[cell(P[i])].push_back(static_cast<int>(i));
  std::vector<int> out(P.size(), -1);
  for (std::size_t i = 0; i < P.size(); ++i) {
    glm::vec3 q(-P[i].x, P[i].y, P[i].z);
    auto c = cell(q);
    float best = tol;
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dz = -1; dz <= 1; ++dz) {
          auto it = grid.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == grid.end()) continue;
          for (int j : it->second) {
            float d = glm::length(P[j] - q);
            if (d < best) { best = d; out[i] = j; }
          }
        }
  }
  return out;
}

std::vector<Target> buildTargets(const Head& h, const std::vector<glm::vec3>& heads) {
  Ctx c;
  c.h = &h;
  c.s = &h.surf;
  c.N = topoNormals(h.surf, h.surf.P);
  c.heads = heads;
  c.L = findLandmarks(h);
  computeMargins(c);
  const std::vector<int> mir = mirrorMap(h.surf.P, 0.003f);
  auto symmetrise = [&](Field& f) {
    Field g = f;
    for (std::size_t v = 0; v < f.size(); ++v)
      if (mir[v] >= 0) g[v] = 0.5f * (f[v] + glm::vec3(-f[mir[v]].x, f[mir[v]].y, f[mir[v]].z));
    f = g;
  };
  std::vector<Target> out;
  for (const Def& d : defs()) {
    if (d.lateral) {
      for (int s : {1, -1}) {
        c.side = s;
        out.push_back({std::string(d.name) + (s > 0 ? "_L" : "_R"), d.fn(c)});
      }
      c.side = 1;
      // Exact mirror twins: R takes the mirrored L delta wherever a vertex has a twin.
      Field& L = out[out.size() - 2].d;
      Field& R = out.back().d;
      for (std::size_t v = 0; v < L.size(); ++v)
        if (mir[v] >= 0) R[mir[v]] = glm::vec3(-L[v].x, L[v].y, L[v].z);
    } else if (std::string(d.name) == "AU45") {
      Field f = zero(c);
      for (int s : {1, -1}) {
        c.side = s;
        add(f, lids(c, 1.0f, 1.0f));
      }
      c.side = 1;
      out.push_back({"AU45", f});
    } else if (std::string(d.name) == "AU39") {
      Field f = zero(c);
      for (int s : {1, -1}) {
        c.side = s;
        add(f, au39(c));
      }
      c.side = 1;
      out.push_back({"AU39", f});
    } else {
      out.push_back({d.name, d.fn(c)});
    }
    if (!d.lateral) symmetrise(out.back().d);
  }
  return out;
}

}  // namespace facegen
