#include "bake.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wunused-function"
#endif
#include <stb_image_write.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace facegen {

namespace {

void pngSink(void* ctx, void* data, int size) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(ctx);
  const auto* p = static_cast<const std::uint8_t*>(data);
  out->insert(out->end(), p, p + size);
}

std::uint32_t hash3(int x, int y, int z) {
  std::uint32_t h = std::uint32_t(x) * 73856093u ^ std::uint32_t(y) * 19349663u ^ std::uint32_t(z) * 83492791u;
  h ^= h >> 13;
  h *= 0x5bd1e995u;
  h ^= h >> 15;
  return h;
}
float lerp(float a, float b, float t) { return a + (b - a) * t; }
float smooth(float a, float b, float x) {
  const float t = std::clamp((x - a) / (b - a), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}
glm::vec3 mixc(glm::vec3 a, glm::vec3 b, float t) { return a + (b - a) * std::clamp(t, 0.0f, 1.0f); }
std::uint8_t toByte(float x, bool srgb) {
  x = std::clamp(x, 0.0f, 1.0f);
  if (srgb) x = x <= 0.0031308f ? 12.92f * x : 1.055f * std::pow(x, 1.0f / 2.4f) - 0.055f;
  return std::uint8_t(std::lround(x * 255.0f));
}

// Distance from q to segment ab (2D), and the parameter along it.
float segDist(glm::vec2 q, glm::vec2 a, glm::vec2 b, float& t) {
  const glm::vec2 ab = b - a;
  t = std::clamp(glm::dot(q - a, ab) / std::max(glm::dot(ab, ab), 1e-12f), 0.0f, 1.0f);
  return glm::length(q - (a + t * ab));
}

// Signed distance to a closed 2D polygon (negative inside).
float polyDist(glm::vec2 q, const glm::vec2* pts, int n) {
  float d = 1e9f;
  bool inside = false;
  for (int i = 0, j = n - 1; i < n; j = i++) {
    float t;
    d = std::min(d, segDist(q, pts[j], pts[i], t));
    if ((pts[i].y > q.y) != (pts[j].y > q.y) &&
        q.x < (pts[j].x - pts[i].x) * (q.y - pts[i].y) / (pts[j].y - pts[i].y) + pts[i].x)
      inside = !inside;
  }
  return inside ? -d : d;
}
// The surface gradients of glTF u and v on one triangle (corners c of face f),
// as unit vectors: the dual basis of dP/du, dP/dv in the triangle's plane.
void uvGradients(const ObjMesh& m, const ObjFace& f, const int* c, int tile, glm::vec3& gu, glm::vec3& gv) {
  glm::vec3 p[3];
  glm::vec2 t[3];
  for (int i = 0; i < 3; ++i) {
    p[i] = m.v[std::size_t(f.v[std::size_t(c[i])])];
    const glm::vec2 uv = m.vt[std::size_t(f.t[std::size_t(c[i])])];
    t[i] = glm::vec2(uv.x - float(tile), 1.0f - uv.y);
  }
  const glm::vec3 e1 = p[1] - p[0], e2 = p[2] - p[0];
  const glm::vec2 d1 = t[1] - t[0], d2 = t[2] - t[0];
  const float det = d1.x * d2.y - d2.x * d1.y;
  gu = gv = glm::vec3(0.0f);
  if (std::abs(det) < 1e-12f) return;
  const glm::vec3 dPdu = (e1 * d2.y - e2 * d1.y) / det, dPdv = (e2 * d1.x - e1 * d2.x) / det;
  const glm::vec3 n = glm::cross(e1, e2);
  if (glm::length(n) < 1e-12f) return;
  const glm::vec3 nn = glm::normalize(n);
  gu = glm::cross(dPdv, nn), gv = glm::cross(nn, dPdu);  // dual basis up to the common factor nn.(dPdu x dPdv)
  const float s = glm::dot(nn, glm::cross(dPdu, dPdv)) < 0.0f ? -1.0f : 1.0f;
  if (glm::length(gu) > 0.0f) gu = glm::normalize(gu) * s;
  if (glm::length(gv) > 0.0f) gv = glm::normalize(gv) * s;
}

}  // namespace

std::vector<std::uint8_t> encodePng(const Image& img) {
  std::vector<std::uint8_t> out;
  stbi_write_png_compression_level = 9;
  if (!stbi_write_png_to_func(pngSink, &out, img.w, img.h, img.comp, img.px.data(), img.w * img.comp))
    throw std::runtime_error("PNG encoding failed");
  return out;
}

float valueNoise(const glm::vec3& p) {
  const glm::vec3 f = glm::floor(p);
  glm::vec3 t = p - f;
  t = t * t * (3.0f - 2.0f * t);
  const int x = int(f.x), y = int(f.y), z = int(f.z);
  auto r = [&](int a, int b, int c) { return float(hash3(x + a, y + b, z + c) & 0xffff) / 65535.0f; };
  const float c00 = lerp(r(0, 0, 0), r(1, 0, 0), t.x), c10 = lerp(r(0, 1, 0), r(1, 1, 0), t.x);
  const float c01 = lerp(r(0, 0, 1), r(1, 0, 1), t.x), c11 = lerp(r(0, 1, 1), r(1, 1, 1), t.x);
  return lerp(lerp(c00, c10, t.y), lerp(c01, c11, t.y), t.z);
}

float fbm(const glm::vec3& p, int octaves) {
  float sum = 0.0f, amp = 0.5f, norm = 0.0f;
  glm::vec3 q = p;
  for (int i = 0; i < octaves; ++i) {
    sum += amp * valueNoise(q);
    norm += amp;
    amp *= 0.5f;
    q = q * 2.03f + glm::vec3(17.1f, 3.7f, 9.2f);
  }
  return sum / norm;
}

Image bake(const ObjMesh& m, const std::vector<glm::vec3>& normals, const std::vector<std::size_t>& faces, int tile,
           int size, int comp, bool srgb, const Shade& shade, const std::vector<float>* scalar) {
  Image img;
  img.w = img.h = size;
  img.comp = comp;
  std::vector<glm::vec4> col(std::size_t(size) * std::size_t(size), glm::vec4(0.0f));
  std::vector<std::uint8_t> filled(col.size(), 0);
  for (std::size_t fi : faces) {
    const ObjFace& f = m.f[fi];
    for (int k = 1; k + 1 < f.n; ++k) {
      const int c[3] = {0, k, k + 1};
      glm::vec2 q[3] = {};
      bool ok = true;
      for (int i = 0; i < 3; ++i) {
        const int t = f.t[std::size_t(c[i])];
        if (t < 0) ok = false;
        else {
          const glm::vec2 uv = m.vt[std::size_t(t)];
          q[i] = glm::vec2((uv.x - float(tile)) * float(size), (1.0f - uv.y) * float(size));
        }
      }
      if (!ok) continue;
      const float area = (q[1].x - q[0].x) * (q[2].y - q[0].y) - (q[2].x - q[0].x) * (q[1].y - q[0].y);
      if (std::abs(area) < 1e-12f) continue;
      glm::vec3 gu, gv;
      uvGradients(m, f, c, tile, gu, gv);
      const int x0 = std::max(0, int(std::floor(std::min({q[0].x, q[1].x, q[2].x})))),
                x1 = std::min(size - 1, int(std::ceil(std::max({q[0].x, q[1].x, q[2].x})))),
                y0 = std::max(0, int(std::floor(std::min({q[0].y, q[1].y, q[2].y})))),
                y1 = std::min(size - 1, int(std::ceil(std::max({q[0].y, q[1].y, q[2].y}))));
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
          const glm::vec2 s(float(x) + 0.5f, float(y) + 0.5f);
          const float b1 = ((s.x - q[0].x) * (q[2].y - q[0].y) - (q[2].x - q[0].x) * (s.y - q[0].y)) / area;
          const float b2 = ((q[1].x - q[0].x) * (s.y - q[0].y) - (s.x - q[0].x) * (q[1].y - q[0].y)) / area;
          const float b0 = 1.0f - b1 - b2;
          constexpr float e = -1e-4f;
          if (b0 < e || b1 < e || b2 < e) continue;
          const std::size_t at = std::size_t(y) * std::size_t(size) + std::size_t(x);
          if (filled[at]) continue;
          const std::size_t v[3] = {std::size_t(f.v[std::size_t(c[0])]), std::size_t(f.v[std::size_t(c[1])]),
                                    std::size_t(f.v[std::size_t(c[2])])};
          Texel tx;
          tx.p = b0 * m.v[v[0]] + b1 * m.v[v[1]] + b2 * m.v[v[2]];
          tx.n = glm::normalize(b0 * normals[v[0]] + b1 * normals[v[1]] + b2 * normals[v[2]] + glm::vec3(1e-9f));
          tx.s = scalar ? b0 * (*scalar)[v[0]] + b1 * (*scalar)[v[1]] + b2 * (*scalar)[v[2]] : 0.0f;
          const glm::vec2 uv0 = m.vt[std::size_t(f.t[std::size_t(c[0])])], uv1 = m.vt[std::size_t(f.t[std::size_t(c[1])])],
                          uv2 = m.vt[std::size_t(f.t[std::size_t(c[2])])];
          tx.uv = b0 * uv0 + b1 * uv1 + b2 * uv2 - glm::vec2(float(tile), 0.0f);
          tx.gu = gu, tx.gv = gv;
          col[at] = shade(tx);
          filled[at] = 1;
        }
    }
  }
  // Grow the islands: each empty texel next to filled ones takes their mean.
  for (int pass = 0; pass < 6; ++pass) {
    std::vector<std::uint8_t> next = filled;
    std::vector<glm::vec4> out = col;
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) {
        const std::size_t at = std::size_t(y) * std::size_t(size) + std::size_t(x);
        if (filled[at]) continue;
        glm::vec4 sum(0.0f);
        int n = 0;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int xx = x + dx, yy = y + dy;
            if (xx < 0 || yy < 0 || xx >= size || yy >= size) continue;
            const std::size_t b = std::size_t(yy) * std::size_t(size) + std::size_t(xx);
            if (filled[b]) sum += col[b], ++n;
          }
        if (n) out[at] = sum / float(n), next[at] = 1;
      }
    col.swap(out);
    filled.swap(next);
  }
  img.px.resize(col.size() * std::size_t(comp));
  for (std::size_t i = 0; i < col.size(); ++i)
    for (int k = 0; k < comp; ++k)
      img.px[i * std::size_t(comp) + std::size_t(k)] = toByte(col[i][k], srgb && k < 3);
  return img;
}

namespace {

// Brow hairs as strokes: one hair rooted at a random point of each 0.07 cm
// cell, 2.5-5 mm long along `dir` (turned up to 0.3 rad either way), about
// 0.1 mm thick at the root and thinning to the tip. Returns the coverage at q
// (0..1). Strokes, not stretched noise: noise stretched along a direction
// that turns across the brow shears into swirls like wood grain.
float browHairs(glm::vec2 q, glm::vec2 dir, int side) {
  constexpr float cell = 0.07f, reach = 0.5f;
  const int span = int(std::ceil(reach / cell));
  const int ci = int(std::floor(q.x / cell)), cj = int(std::floor(q.y / cell));
  float cover = 0.0f;
  for (int j = cj - span; j <= cj + span; ++j) {
    for (int i = ci - span; i <= ci + span; ++i) {
      // One hash per hair: its bytes give the root (0, 1), the turn (2) and
      // the length (3); the bend and the darkness reuse bytes 2 and 1. (Bytes
      // of a second hash there changed no look but moved dlib's integer mouth
      // landmarks by a pixel, enough to flip the borderline AU12R and AU16L
      // readings of landmark_check.dlib_reads_the_head.)
      const std::uint32_t h = hash3(i, j, 977 + side);
      auto unit = [&](int k) { return float((h >> (k * 8)) & 0xff) / 255.0f; };
      const glm::vec2 root((float(i) + unit(0)) * cell, (float(j) + unit(1)) * cell);
      const float turn = (unit(2) - 0.5f) * 0.6f, len = 0.25f + 0.25f * unit(3);
      const glm::vec2 d(dir.x * std::cos(turn) - dir.y * std::sin(turn), dir.x * std::sin(turn) + dir.y * std::cos(turn));
      // Hairs grow from the root along d and curve a little, the way they turn.
      const float t = std::clamp(glm::dot(q - root, d) / len, 0.0f, 1.0f);
      const glm::vec2 bend = glm::vec2(-d.y, d.x) * (0.03f * (unit(2) - 0.5f) * t * t);
      const float dist = glm::length(q - (root + d * (t * len) + bend));
      const float width = 0.012f * (1.0f - 0.7f * t);
      cover = std::max(cover, (1.0f - smooth(width * 0.5f, width + 0.012f, dist)) * (0.6f + 0.4f * unit(1)));
    }
  }
  return cover;
}

}  // namespace

glm::vec4 skinColour(const FaceFrame& f, const Texel& t) {
  const glm::vec3 p = t.p;
  const auto& L = f.lm;
  // A near-white multiplier: the skin tone is the material's colour (--skin).
  glm::vec3 c(0.93f, 0.93f, 0.93f);
  // Low-frequency mottling and pores (pores denser on the nose and cheeks).
  const float mottle = fbm(p * 0.9f, 3) - 0.5f;
  c *= 1.0f + 0.07f * mottle;
  c = mixc(c, c * glm::vec3(1.0f, 0.93f, 0.92f), smooth(0.45f, 0.75f, fbm(p * 2.2f + glm::vec3(5.0f), 2)) * 0.5f);
  const float noseCheek = std::exp(-glm::length(glm::vec2(p.x, p.y - L[30].y)) / 4.0f);
  const float pore = smooth(0.72f, 0.92f, valueNoise(p * 34.0f));
  c *= 1.0f - pore * (0.05f + 0.06f * noseCheek);
  const float fine = valueNoise(p * 90.0f);
  c *= 0.985f + 0.03f * fine;
  // Blood under the skin: cheeks, nose, ears a little redder; under the eyes a little darker.
  auto gauss = [&](glm::vec3 q, float s) { return std::exp(-glm::dot(p - q, p - q) / (2.0f * s * s)); };
  const glm::vec3 cheekL = (L[45] + L[54]) * 0.5f + glm::vec3(0.6f, 0.0f, -0.3f);
  const glm::vec3 cheekR = (L[36] + L[48]) * 0.5f + glm::vec3(-0.6f, 0.0f, -0.3f);
  const float red = 0.55f * (gauss(cheekL, 1.7f) + gauss(cheekR, 1.7f)) + 0.45f * gauss(L[30], 0.9f) +
                    0.3f * gauss(L[33], 0.7f);
  c *= mixc(glm::vec3(1.0f), glm::vec3(1.0f, 0.86f, 0.84f), red);
  const glm::vec3 eyeMid[2] = {(L[42] + L[45]) * 0.5f, (L[36] + L[39]) * 0.5f};
  for (const glm::vec3& e : eyeMid) {
    const float under = gauss(e + glm::vec3(0.0f, -0.75f, 0.1f), 0.55f);
    c *= mixc(glm::vec3(1.0f), glm::vec3(0.9f, 0.86f, 0.9f), under * 0.8f);
  }
  // Lips: inside the outer lip contour (landmarks 48-59), on the front of the face.
  glm::vec2 lip[12];
  float lipZ = 1e9f;
  for (int i = 0; i < 12; ++i) lip[i] = glm::vec2(L[48 + i].x, L[48 + i].y), lipZ = std::min(lipZ, L[48 + i].z);
  if (p.z > lipZ - 1.0f) {
    const float d = polyDist(glm::vec2(p.x, p.y), lip, 12);
    const float inLip = 1.0f - smooth(-0.05f, 0.12f, d);
    if (inLip > 0.0f) {
      const float lines = 0.92f + 0.08f * valueNoise(glm::vec3(p.x * 30.0f, p.y * 3.0f, 1.0f));
      c = mixc(c, glm::vec3(0.82f, 0.45f, 0.45f) * lines, inLip);
    }
  }
  // Eyebrows: a tapering band along ICT's brow landmarks (17-21 and 22-26),
  // hair strokes pointing up at the inner end and outward laterally.
  for (int side = 0; side < 2; ++side) {
    glm::vec3 b[5];
    for (int i = 0; i < 5; ++i) b[i] = side == 0 ? L[22 + i] : L[21 - i];  // b[0] = inner end
    if (p.z < std::min(b[0].z, b[4].z) - 2.0f) continue;
    if (std::abs(p.x) < 0.2f || (p.x > 0.0f) != (b[0].x > 0.0f)) continue;
    // Band centre a little below the landmark line (the landmarks trace the brow's upper half).
    const glm::vec2 q(p.x, p.y);
    float best = 1e9f, along = 0.0f, total = 0.0f;
    float segLen[4];
    for (int i = 0; i < 4; ++i) segLen[i] = glm::length(glm::vec2(b[i + 1] - b[i])), total += segLen[i];
    float acc = 0.0f;
    glm::vec2 dirAlong(1, 0);
    for (int i = 0; i < 4; ++i) {
      float tt;
      const glm::vec2 a2(b[i].x, b[i].y - 0.12f), b2(b[i + 1].x, b[i + 1].y - 0.12f);
      const float d = segDist(q, a2, b2, tt);
      if (d < best) best = d, along = (acc + tt * segLen[i]) / total, dirAlong = glm::normalize(b2 - a2);
      acc += segLen[i];
    }
    // Beyond the inner end the band stops.
    const glm::vec2 inner(b[0].x, b[0].y - 0.12f);
    const float past = glm::dot(q - inner, -dirAlong);
    const float half = 0.5f - 0.28f * along;
    float cover = 1.0f - smooth(0.55f, 1.0f, best / half + 0.25f * (fbm(p * 3.0f, 2) - 0.5f));
    // The brow's head thins out over 7 mm along a ragged edge: there the
    // hairs stand apart (no fill under them), as in a real brow, instead of
    // a band cut square.
    const float head = smooth(-0.6f, 0.1f, past + 0.25f * (fbm(p * 4.0f, 2) - 0.5f));
    cover *= 1.0f - head;
    cover *= 1.0f - smooth(0.93f, 1.0f, along);
    if (cover <= 0.0f) continue;
    const glm::vec2 out = dirAlong * (side == 0 ? 1.0f : 1.0f);
    const glm::vec2 hairDir = glm::normalize(glm::mix(glm::vec2(0.25f * (b[0].x > 0 ? 1.0f : -1.0f), 1.0f), out,
                                                      smooth(0.05f, 0.5f, along)));
    const float hair = browHairs(q, hairDir, side);
    const float density = cover * (0.25f * (1.0f - smooth(-0.9f, -0.2f, past)) + 0.75f * hair);
    c = mixc(c, glm::vec3(0.06f, 0.045f, 0.035f), density * 0.95f);
  }
  return glm::vec4(c, 1.0f);
}

glm::vec4 scleraColour(const FaceFrame& f, const Texel& t) {
  const int e = t.p.x >= 0.0f ? 0 : 1;
  const glm::vec3 d = glm::normalize(t.p - f.eyeCentre[e]);
  const float theta = std::acos(std::clamp(glm::dot(d, f.eyeAxis[e]), -1.0f, 1.0f));
  glm::vec3 c(0.86f, 0.83f, 0.8f);
  c *= 0.97f + 0.05f * fbm(d * 6.0f, 2);
  // Faint vessels: thin ridges of noise, more toward the corners.
  const float ridge = 1.0f - std::abs(2.0f * fbm(d * 5.0f + glm::vec3(3.0f), 3) - 1.0f);
  const float vessel = smooth(0.9f, 0.97f, ridge) * smooth(0.5f, 1.2f, theta);
  c = mixc(c, glm::vec3(0.72f, 0.32f, 0.3f), vessel * 0.55f);
  c = mixc(c, c * glm::vec3(0.92f, 0.88f, 0.85f), smooth(0.8f, 1.4f, theta));
  return glm::vec4(c, 1.0f);
}

glm::vec4 irisColour(const FaceFrame& f, const Texel& t) {
  const int e = t.p.x >= 0.0f ? 0 : 1;
  const glm::vec3 r = t.p - f.eyeCentre[e];
  const float axial = glm::dot(r, f.eyeAxis[e]);
  const glm::vec3 radial = r - axial * f.eyeAxis[e];
  const float rho = glm::length(radial) / f.irisRadius[e];
  // Angle around the axis, for radial fibres.
  const glm::vec3 ux = glm::normalize(glm::cross(glm::vec3(0, 1, 0), f.eyeAxis[e]));
  const glm::vec3 uy = glm::cross(f.eyeAxis[e], ux);
  const float phi = std::atan2(glm::dot(radial, uy), glm::dot(radial, ux));
  // Greyscale structure; the iris colour is the material's (--eyes).
  const float fibres = fbm(glm::vec3(std::cos(phi) * 14.0f, std::sin(phi) * 14.0f, rho * 2.5f), 3);
  float g = 0.55f + 0.55f * (fibres - 0.5f);
  g *= 1.0f + 0.35f * std::exp(-std::pow((rho - 0.5f) / 0.07f, 2.0f));  // collarette
  g *= 1.0f - 0.6f * smooth(0.82f, 0.98f, rho);                        // limbal ring
  g = std::clamp(g, 0.0f, 1.0f);
  glm::vec3 c(g);
  // Pupil (black) and the deep inside of the eye.
  const float pupil = 1.0f - smooth(0.3f, 0.36f, rho);
  c = mixc(c, glm::vec3(0.005f), pupil);
  if (axial < 0.55f * f.eyeRadius[e]) c = glm::vec3(0.005f);
  // Past the limbus the iris mesh is sclera-white.
  c = mixc(c, glm::vec3(0.86f, 0.83f, 0.8f), smooth(1.0f, 1.06f, rho));
  return glm::vec4(c, 1.0f);
}

glm::vec4 occlusionColour(const FaceFrame& f, const Texel& t) {
  const int e = t.p.x >= 0.0f ? 0 : 1;
  const glm::vec3 d = glm::normalize(t.p - f.eyeCentre[e]);
  const float theta = std::acos(std::clamp(glm::dot(d, f.eyeAxis[e]), -1.0f, 1.0f));
  const float irisTheta = std::asin(std::clamp(f.irisRadius[e] / f.eyeRadius[e], 0.0f, 1.0f));
  float a = 0.45f * smooth(irisTheta * 0.9f, irisTheta * 1.8f, theta);
  if (d.y > 0.0f) a *= 1.0f + 0.6f * d.y;  // the upper lid shades more
  return glm::vec4(0.02f, 0.01f, 0.01f, std::clamp(a, 0.0f, 0.85f));
}

glm::vec4 lashColour(const Texel& t) {
  const float u = t.uv.x;
  const float tip = std::clamp(t.s, 0.0f, 1.0f);
  // Strands across u: about 9 per uv column of the strip, each bending a little.
  float a = 0.0f;
  const float freq = 260.0f;
  const float x = u * freq;
  const int cell = int(std::floor(x));
  for (int k = -1; k <= 1; ++k) {
    const int c = cell + k;
    const std::uint32_t h = hash3(c, 7, 3);
    if ((h & 3u) == 0u) continue;  // gaps between strands
    const float centre = float(c) + 0.5f + (float((h >> 4) & 255u) / 255.0f - 0.5f) * 0.6f +
                         tip * tip * (float((h >> 12) & 255u) / 255.0f - 0.5f) * 1.2f;
    const float len = 0.55f + 0.45f * float((h >> 20) & 255u) / 255.0f;
    const float width = 0.32f * (1.0f - 0.75f * tip / len);
    const float along = 1.0f - smooth(len * 0.7f, len, tip);
    const float dx = (x - centre) / std::max(width, 0.05f);
    a = std::max(a, std::exp(-dx * dx) * along);
  }
  return glm::vec4(0.03f, 0.022f, 0.018f, std::clamp(a * 1.1f, 0.0f, 1.0f));
}

}  // namespace facegen
