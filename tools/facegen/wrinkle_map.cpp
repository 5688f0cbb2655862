#include "wrinkle_map.hpp"

#include <algorithm>
#include <cmath>

namespace facegen {

namespace {

using nlohmann::json;

float smooth(float a, float b, float x) {
  const float t = std::clamp((x - a) / (b - a), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}
glm::vec2 xy(glm::vec3 p) { return glm::vec2(p.x, p.y); }

// A quadratic Bezier curve as a polyline of n segments.
std::vector<glm::vec2> curve(glm::vec2 a, glm::vec2 c, glm::vec2 b, int n = 12) {
  std::vector<glm::vec2> out;
  for (int i = 0; i <= n; ++i) {
    const float t = float(i) / float(n);
    out.push_back((1 - t) * (1 - t) * a + 2 * (1 - t) * t * c + t * t * b);
  }
  return out;
}
glm::vec2 mirror(glm::vec2 p) { return glm::vec2(-p.x, p.y); }
std::vector<glm::vec2> mirror(std::vector<glm::vec2> l) {
  for (glm::vec2& p : l) p = mirror(p);
  return l;
}

// Forehead: four horizontal lines above the brows, arched a little over
// each brow and broken here and there (AU1 medially, AU2 laterally).
void foreheadLines(const FaceFrame& fr, std::vector<Crease>& out) {
  float top = -1e9f;
  for (int i = 17; i <= 26; ++i) top = std::max(top, fr.lm[std::size_t(i)].y);
  for (int k = 0; k < 4; ++k) {
    const float y = top + 0.9f + 0.8f * float(k), half = 4.6f - 0.45f * float(k);
    std::vector<glm::vec2> l;
    for (int i = 0; i <= 24; ++i) {
      const float x = -half + 2.0f * half * float(i) / 24.0f;
      l.push_back({x, y + 0.22f * std::exp(-std::pow((std::abs(x) - 2.4f) / 1.8f, 2.0f)) - 0.012f * x * x});
    }
    out.push_back({l, 0.2f, 0.085f - 0.01f * float(k), float(k)});
  }
}

// Glabella: the vertical "11" lines between the brow heads and, lower, the
// horizontal line across the nose root (AU4).
void glabellaLines(const FaceFrame& fr, std::vector<Crease>& out) {
  const auto& L = fr.lm;
  const float base = std::min(L[21].y, L[22].y) - 0.75f;
  for (float s : {1.0f, -1.0f}) {
    out.push_back({{{s * 0.42f, base}, {s * 0.5f, base + 0.6f}, {s * 0.58f, base + 1.2f}}, 0.14f, 0.08f});
    out.push_back({{{s * 0.95f, base + 0.3f}, {s * 1.08f, base + 0.7f}, {s * 1.2f, base + 1.05f}}, 0.08f, 0.035f});
  }
  const float root = base - 0.4f;
  out.push_back({curve({-0.85f, root - 0.08f}, {0.0f, root + 0.1f}, {0.85f, root - 0.08f}), 0.09f, 0.05f});
}

// Nose root and bridge: the "bunny lines" across the upper bridge, bending
// down over its sides (AU9).
void noseLines(const FaceFrame& fr, std::vector<Crease>& out) {
  const auto& L = fr.lm;
  const float base = std::min(L[21].y, L[22].y) - 1.15f;  // the AU4 root line
  for (int k = 0; k < 3; ++k) {
    const float y = base - 0.5f - 0.33f * float(k), half = 1.05f - 0.08f * float(k);
    out.push_back({curve({-half, y - 0.45f}, {0.0f, y + 0.25f}, {half, y - 0.45f}), 0.08f, 0.05f, 10.0f + float(k)});
  }
}

// Crow's feet: a fan of lines from just past each eye's outer corner (AU6).
void crowsFeet(const FaceFrame& fr, std::vector<Crease>& out) {
  const glm::vec2 corner = xy(fr.lm[45]);
  const float angle[4] = {-0.7f, -0.28f, 0.12f, 0.5f}, length[4] = {1.3f, 1.6f, 1.5f, 1.15f};
  for (int k = 0; k < 4; ++k) {
    const glm::vec2 d(std::cos(angle[k]), std::sin(angle[k])), bend(-d.y * 0.1f, d.x * 0.1f);
    const glm::vec2 a = corner + glm::vec2(0.3f, 0.0f) + 0.3f * d, b = a + length[k] * d;
    const std::vector<glm::vec2> l = curve(a, (a + b) * 0.5f + bend, b, 6);
    out.push_back({l, 0.085f, 0.045f, 20.0f + float(k)});
    out.push_back({mirror(l), 0.085f, 0.045f, 30.0f + float(k)});
  }
}

// Nasolabial folds: from above the nose wing down and out past the mouth
// corner (deepened by AU12 and AU10).
void nasolabialFolds(const FaceFrame& fr, std::vector<Crease>& out) {
  const auto& L = fr.lm;
  const glm::vec2 a = xy(L[35]) + glm::vec2(0.45f, 0.35f), b = xy(L[54]) + glm::vec2(0.9f, -0.7f);
  const glm::vec2 c(b.x + 0.2f, (a.y + b.y) * 0.5f + 0.35f);
  const std::vector<glm::vec2> l = curve(a, c, b);
  out.push_back({l, 0.2f, 0.13f});
  out.push_back({mirror(l), 0.2f, 0.13f});
}

}  // namespace

std::vector<Crease> headCreases(const FaceFrame& fr) {
  std::vector<Crease> c;
  foreheadLines(fr, c);
  glabellaLines(fr, c);
  noseLines(fr, c);
  crowsFeet(fr, c);
  nasolabialFolds(fr, c);
  return c;
}

float creaseHeight(const std::vector<Crease>& creases, glm::vec2 q) {
  float h = 0.0f;
  for (const Crease& c : creases) {
    float best = 1e9f, along = 0.0f, total = 0.0f;
    for (std::size_t i = 0; i + 1 < c.line.size(); ++i) {
      const glm::vec2 a = c.line[i], ab = c.line[i + 1] - a;
      const float len = glm::length(ab);
      const float t = std::clamp(glm::dot(q - a, ab) / std::max(len * len, 1e-12f), 0.0f, 1.0f);
      const float d = glm::length(q - (a + t * ab));
      if (d < best) best = d, along = total + t * len;
      total += len;
    }
    if (best > 4.0f * c.width) continue;
    const float u = along / std::max(total, 1e-6f);
    // Deepest in the middle, fading out over a third of the length at each
    // end, and where broken, fading over several millimetres: a crease that
    // stops within a millimetre or two reads as a cut, not a fold.
    float depth = c.depth * smooth(0.0f, 0.35f, u) * (1.0f - smooth(0.65f, 1.0f, u));
    if (c.breaks >= 0.0f) depth *= smooth(0.1f, 0.6f, valueNoise(glm::vec3(along * 0.8f, c.breaks * 7.1f, 2.0f)));
    // A trough with soft shoulders: a narrow dip minus a wide, low bump.
    const float r = best / c.width;
    h -= depth * (1.2f * std::exp(-r * r) - 0.2f * std::exp(-r * r / 6.25f));
  }
  return h;
}

glm::vec4 wrinkleTexel(const std::vector<Crease>& creases, const Texel& t) {
  constexpr float e = 0.01f;  // cm
  const glm::vec2 q = xy(t.p);
  const glm::vec3 grad((creaseHeight(creases, q + glm::vec2(e, 0)) - creaseHeight(creases, q - glm::vec2(e, 0))) / (2 * e),
                       (creaseHeight(creases, q + glm::vec2(0, e)) - creaseHeight(creases, q - glm::vec2(0, e))) / (2 * e),
                       0.0f);
  // The height's surface gradient in the (gu, gv) frame: g = a gu + b gv.
  const glm::vec3 g = grad - t.n * glm::dot(t.n, grad);
  const float uu = glm::dot(t.gu, t.gu), uv = glm::dot(t.gu, t.gv), vv = glm::dot(t.gv, t.gv);
  const float det = uu * vv - uv * uv;
  glm::vec2 s(0.0f);
  if (std::abs(det) > 1e-6f) {
    const float gu = glm::dot(g, t.gu), gv = glm::dot(g, t.gv);
    s = -glm::vec2((vv * gu - uv * gv) / det, (uu * gv - uv * gu) / det);  // the normal tilts down the slope
  }
  s = glm::clamp(s * smooth(0.0f, 0.3f, t.n.z), glm::vec2(-1.0f), glm::vec2(1.0f));  // front-facing skin only
  const float z = std::sqrt(std::max(0.0f, 1.0f - glm::dot(s, s)));
  auto enc = [](float x) { return (128.0f + 127.0f * x) / 255.0f; };
  return glm::vec4(enc(s.x), enc(s.y), enc(z), 1.0f);
}

std::vector<WrinkleRegionSpec> headWrinkleRegions() {
  std::vector<WrinkleRegionSpec> r;
  for (const char* side : {"_L", "_R"}) {
    const std::string s = side;
    r.push_back({"foreheadInner" + s, {{"browInnerUp" + s, 1.0f}}});
    r.push_back({"foreheadOuter" + s, {{"browOuterUp" + s, 1.0f}}});
    r.push_back({"glabella" + s, {{"browDown" + s, 1.0f}}});
    r.push_back({"noseRoot" + s, {{"noseSneer" + s, 1.0f}}});
    r.push_back({"crowsFeet" + s, {{"cheekRaiser" + s, 1.0f}, {"cheekSquint" + s, 0.6f}}});
    r.push_back({"nasolabial" + s, {{"mouthSmile" + s, 1.0f}, {"mouthUpperUp" + s, 0.7f}}});
  }
  return r;
}

float regionMask(const FaceFrame& fr, std::size_t region, glm::vec3 p, glm::vec3 n) {
  const auto& L = fr.lm;
  const bool left = region < 6;
  const float x = left ? p.x : -p.x;  // the left side's frame
  const float side = smooth(-0.6f, 0.6f, x);
  float top = -1e9f;
  for (int i = 17; i <= 26; ++i) top = std::max(top, L[std::size_t(i)].y);
  const float brow = std::min(L[21].y, L[22].y);
  const float front = smooth(0.0f, 0.3f, n.z);  // not inside the nostrils, not round the sides
  auto band = [&](float v, float a, float b, float soft) { return smooth(a - soft, a, v) * (1.0f - smooth(b, b + soft, v)); };
  const float forehead = band(p.y, top + 0.6f, top + 3.6f, 0.3f) * (1.0f - smooth(4.6f, 5.6f, std::abs(x)));
  const glm::vec2 eye = xy(left ? L[45] : L[36]) * glm::vec2(left ? 1.0f : -1.0f, 1.0f);
  const glm::vec2 wing = xy(left ? L[35] : L[31]) * glm::vec2(left ? 1.0f : -1.0f, 1.0f);
  const glm::vec2 mouth = xy(left ? L[54] : L[48]) * glm::vec2(left ? 1.0f : -1.0f, 1.0f);
  float m = 0.0f;
  switch (region % 6) {
    case 0: m = forehead * (1.0f - smooth(1.5f, 3.5f, std::abs(x))) * side; break;
    case 1: m = forehead * smooth(0.8f, 2.8f, std::abs(x)) * side; break;
    case 2: m = band(p.y, brow - 1.4f, brow + 0.9f, 0.25f) * (1.0f - smooth(1.4f, 1.8f, std::abs(x))) * side; break;
    case 3: m = band(p.y, brow - 2.9f, brow - 1.45f, 0.3f) * (1.0f - smooth(1.2f, 1.7f, std::abs(x))) * side; break;
    case 4: m = (1.0f - smooth(1.5f, 2.3f, glm::length(glm::vec2(x, p.y) - eye))) * smooth(eye.x - 0.1f, eye.x + 0.35f, x); break;
    default: {
      const glm::vec2 a = wing + glm::vec2(0.45f, 0.35f), b = mouth + glm::vec2(0.9f, -0.7f);
      const glm::vec2 c(b.x + 0.2f, (a.y + b.y) * 0.5f + 0.35f);
      float d = 1e9f;
      for (const glm::vec2& q : curve(a, c, b, 24)) d = std::min(d, glm::length(glm::vec2(x, p.y) - q));
      m = (1.0f - smooth(0.5f, 1.0f, d)) * smooth(0.3f, 0.8f, x);
    }
  }
  return m * front;
}

std::size_t addWrinkleMap(GlbBuilder& g, const FaceInput& in, const FaceFrame& fr, const Layout& lay,
                          const std::vector<glm::vec3>& objNormals) {
  const std::vector<Crease> creases = headCreases(fr);
  const Image img = bake(in.mesh, objNormals, in.partFaces[kFace], 0, 1024, 3, false,
                         [&](const Texel& t) { return wrinkleTexel(creases, t); });
  const std::vector<std::uint8_t> png = encodePng(img);
  json& j = g.doc();
  j["textures"].push_back({{"sampler", 0}, {"source", g.addPng(png)}});
  const int texture = int(j["textures"].size()) - 1;
  // Masks over the face part's render vertices only (head and eyes stay smooth).
  std::vector<bool> face(lay.topo.size(), false);
  for (std::uint32_t v : lay.triangles[kFace]) face[v] = true;
  json regions = json::array();
  const std::vector<WrinkleRegionSpec> specs = headWrinkleRegions();
  for (std::size_t r = 0; r < specs.size(); ++r) {
    std::vector<unsigned> idx;
    std::vector<float> val;
    for (std::size_t v = 0; v < lay.topo.size(); ++v) {
      const float m = face[v] ? regionMask(fr, r, in.mesh.v[lay.topo[v]], objNormals[lay.topo[v]]) : 0.0f;
      if (m >= 1.0f / 256.0f) idx.push_back(unsigned(v)), val.push_back(std::round(m * 4096.0f) / 4096.0f);
    }
    json targets = json::object();
    for (const auto& [name, gain] : specs[r].targets) targets[name] = std::round(double(gain) * 1000.0) / 1000.0;
    regions.push_back({{"name", specs[r].name}, {"targets", targets},
                       {"mask", g.addSparseScalar(lay.topo.size(), idx, val)}});
  }
  j["meshes"][0]["extras"]["wrinkleMap"] = {{"normalTexture", texture}, {"regions", regions}};
  return png.size();
}

}  // namespace facegen
