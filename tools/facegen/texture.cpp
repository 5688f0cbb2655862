#include "texture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>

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

#include "rig.hpp"

namespace facegen {

namespace {
constexpr float kPi = 3.14159265358979f;

void pngSink(void* ctx, void* data, int size) {
  auto* out = static_cast<std::vector<unsigned char>*>(ctx);
  const auto* p = static_cast<const unsigned char*>(data);
  out->insert(out->end(), p, p + size);
}

std::uint32_t hash3(int x, int y, int z) {
  std::uint32_t h = static_cast<std::uint32_t>(x) * 73856093u ^ static_cast<std::uint32_t>(y) * 19349663u ^
                    static_cast<std::uint32_t>(z) * 83492791u;
  h ^= h >> 13;
  h *= 0x5bd1e995u;
  h ^= h >> 15;
  return h;
}

float lerp(float a, float b, float t) { return a + (b - a) * t; }
glm::vec3 mixc(glm::vec3 a, glm::vec3 b, float t) { return a + (b - a) * std::clamp(t, 0.0f, 1.0f); }
}  // namespace

std::vector<unsigned char> encodePng(const Image& img) {
  std::vector<unsigned char> out;
  stbi_write_png_compression_level = 9;
  if (!stbi_write_png_to_func(pngSink, &out, img.w, img.h, img.comp, img.px.data(), img.w * img.comp))
    throw std::runtime_error("PNG encoding failed");
  return out;
}

float valueNoise(const glm::vec3& p) {
  glm::vec3 f = glm::floor(p);
  glm::vec3 t = p - f;
  t = t * t * (3.0f - 2.0f * t);
  int x = int(f.x), y = int(f.y), z = int(f.z);
  auto r = [&](int a, int b, int c) { return (hash3(x + a, y + b, z + c) & 0xffff) / 65535.0f; };
  float c00 = lerp(r(0, 0, 0), r(1, 0, 0), t.x), c10 = lerp(r(0, 1, 0), r(1, 1, 0), t.x);
  float c01 = lerp(r(0, 0, 1), r(1, 0, 1), t.x), c11 = lerp(r(0, 1, 1), r(1, 1, 1), t.x);
  return lerp(lerp(c00, c10, t.y), lerp(c01, c11, t.y), t.z);
}

float browMask(const glm::vec3& p) {
  // An arched band over each orbit: inner end (0.12, 7.50), peak near x = 0.4, tail (0.62, 7.40).
  float x = std::abs(p.x);
  if (x < 0.08f || x > 0.68f || p.z < 0.9f) return 0.0f;
  float t = (x - 0.10f) / 0.55f;
  float centre = 7.50f + 0.07f * std::sin(std::clamp(t, 0.0f, 1.0f) * kPi * 0.9f) - 0.09f * std::max(0.0f, t - 0.6f);
  float half = 0.046f * (1.0f - 0.65f * std::clamp(t, 0.0f, 1.0f)) + 0.01f;
  float dy = std::abs(p.y - centre) / half;
  float ends = smoothstep(0.09f, 0.15f, x) * (1.0f - smoothstep(0.56f, 0.67f, x));
  return (1.0f - smoothstep(0.45f, 1.0f, dy)) * ends;
}

float browHair(const glm::vec3& p) {
  // Hairs as short strokes: medial hairs point up, lateral ones outward (the brow's
  // natural growth pattern). Two staggered layers of cells, one hair per cell or none.
  const float ax = std::abs(p.x);
  const float t = std::clamp((ax - 0.10f) / 0.55f, 0.0f, 1.0f);
  const float ang = (75.0f - 62.0f * smoothstep(0.0f, 0.45f, t)) * kPi / 180.0f;
  const glm::vec2 dir(std::cos(ang), std::sin(ang)), nrm(-dir.y, dir.x);
  const glm::vec2 q(ax, p.y);
  float best = 0;
  for (int layer = 0; layer < 3; ++layer) {
    const float len = 0.055f, gap = 0.0055f;
    float u = glm::dot(q, dir), v = glm::dot(q, nrm) + layer * gap / 3.0f;
    int iv = int(std::floor(v / gap));
    float off = (hash3(iv, layer, 11) & 0xffff) / 65535.0f * len;
    int iu = int(std::floor((u + off) / len));
    float fu = (u + off) / len - iu, fv = v / gap - iv;
    std::uint32_t hh = hash3(iu, iv, 31 + layer);
    if ((hh & 0xff) > 200) continue;
    float centre = 0.5f + 0.3f * (((hh >> 8) & 0xff) / 255.0f - 0.5f);
    float w = 1.0f - smoothstep(0.12f, 0.32f, std::abs(fv - centre));
    float taper = std::sin(kPi * std::clamp(fu, 0.0f, 1.0f));
    best = std::max(best, w * std::sqrt(taper) * (0.75f + 0.25f * ((hh >> 16) & 0xff) / 255.0f));
  }
  return best;
}

float lipMask(const Head& h, int v) {
  float s = 0;
  for (auto& [b, w] : h.surf.W[v]) {
    const std::string& n = h.bones.names[b];
    if (n == "oris05" || n == "oris01" || n.rfind("oris03", 0) == 0 || n.rfind("oris07", 0) == 0) s += w;
  }
  return std::min(1.0f, s);
}

glm::vec2 eyeUvOf(const glm::vec3& dir) {
  glm::vec3 d = glm::normalize(dir);
  float th = std::acos(std::clamp(d.z, -1.0f, 1.0f));
  float rho = 0.5f * std::sqrt(th / kPi);
  float ph = std::atan2(d.y, d.x);
  return glm::vec2(0.5f + rho * std::cos(ph), 0.5f - rho * std::sin(ph));
}

std::vector<glm::vec2> eyeUv(const Eye& e) {
  std::vector<glm::vec2> uv;
  for (const glm::vec3& p : e.P) uv.push_back(eyeUvOf(p - e.centre));
  return uv;
}

namespace {

Image eyeImage(float eyeRadius) {
  const int S = 512;
  Image img{S, S, 3, std::vector<unsigned char>(S * S * 3)};
  const float irisTh = std::asin(0.058f / eyeRadius);   // iris radius 5.8 mm
  const float pupilTh = std::asin(0.02f / eyeRadius);  // pupil 2 mm
  for (int y = 0; y < S; ++y)
    for (int x = 0; x < S; ++x) {
      float u = (x + 0.5f) / S - 0.5f, v = 0.5f - (y + 0.5f) / S;
      float rho = std::sqrt(u * u + v * v);
      float th = std::min(kPi, (rho / 0.5f) * (rho / 0.5f) * kPi);
      float ph = std::atan2(v, u);
      glm::vec3 c;
      glm::vec3 sclera(0.80f, 0.76f, 0.72f);
      sclera = mixc(sclera, glm::vec3(0.90f, 0.72f, 0.68f), smoothstep(0.9f, 1.6f, th));
      if (th < pupilTh) {
        c = glm::vec3(0.02f);
      } else if (th < irisTh) {
        float r = (th - pupilTh) / (irisTh - pupilTh);
        float fib = valueNoise(glm::vec3(std::cos(ph) * 9.0f, std::sin(ph) * 9.0f, r * 3.0f)) * 0.6f +
                    valueNoise(glm::vec3(ph * 20.0f, r * 2.0f, 0.5f)) * 0.4f;
        glm::vec3 inner(0.42f, 0.28f, 0.11f), outer(0.20f, 0.25f, 0.21f);
        c = mixc(inner, outer, smoothstep(0.15f, 0.6f, r));
        c *= 0.7f + 0.6f * fib;
        c = mixc(c, glm::vec3(0.08f, 0.07f, 0.06f), smoothstep(0.82f, 1.0f, r));  // limbal ring
      } else {
        c = mixc(glm::vec3(0.25f, 0.22f, 0.2f), sclera, smoothstep(irisTh, irisTh + 0.06f, th));
      }
      for (int k = 0; k < 3; ++k)
        img.px[(y * S + x) * 3 + k] = static_cast<unsigned char>(std::clamp(std::pow(c[k], 1.0f / 2.2f), 0.0f, 1.0f) * 255.0f + 0.5f);
    }
  return img;
}

// Rasterise the skin-textured triangles in uv space; `fn(tri, bary)` gives the texel's colour.
void bake(Image& img, const Flat& fl, const std::function<glm::vec3(int part, const unsigned* tri, glm::vec3 bary)>& fn,
          std::vector<unsigned char>* coverage = nullptr) {
  const int W = img.w, H = img.h;
  std::vector<unsigned char> cov(W * H, 0);
  for (int part : {kSkin, kLips, kBrows, kCavity}) {
    const auto& idx = fl.indices[part];
    for (std::size_t i = 0; i + 2 < idx.size(); i += 3) {
      const unsigned* t = &idx[i];
      glm::vec2 a = fl.uv[t[0]] * glm::vec2(W, H), b = fl.uv[t[1]] * glm::vec2(W, H), c = fl.uv[t[2]] * glm::vec2(W, H);
      float area = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
      if (std::abs(area) < 1e-12f) continue;
      int x0 = std::max(0, int(std::floor(std::min({a.x, b.x, c.x})))), x1 = std::min(W - 1, int(std::ceil(std::max({a.x, b.x, c.x}))));
      int y0 = std::max(0, int(std::floor(std::min({a.y, b.y, c.y})))), y1 = std::min(H - 1, int(std::ceil(std::max({a.y, b.y, c.y}))));
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
          glm::vec2 p(x + 0.5f, y + 0.5f);
          float w0 = ((b.x - p.x) * (c.y - p.y) - (c.x - p.x) * (b.y - p.y)) / area;
          float w1 = ((c.x - p.x) * (a.y - p.y) - (a.x - p.x) * (c.y - p.y)) / area;
          float w2 = 1.0f - w0 - w1;
          const float e = -0.02f;
          if (w0 < e || w1 < e || w2 < e) continue;
          glm::vec3 col = fn(part, t, glm::vec3(w0, w1, w2));
          for (int k = 0; k < img.comp && k < 3; ++k)
            img.px[(y * W + x) * img.comp + k] = static_cast<unsigned char>(std::clamp(col[k], 0.0f, 1.0f) * 255.0f + 0.5f);
          cov[y * W + x] = 1;
        }
    }
  }
  // Dilate a few texels so filtering across seams picks up colour, not the background.
  for (int it = 0; it < 4; ++it) {
    std::vector<unsigned char> nc = cov;
    std::vector<unsigned char> px = img.px;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        if (cov[y * W + x]) continue;
        for (auto [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
          int xx = x + dx, yy = y + dy;
          if (xx < 0 || yy < 0 || xx >= W || yy >= H || !cov[yy * W + xx]) continue;
          for (int k = 0; k < img.comp; ++k) px[(y * W + x) * img.comp + k] = img.px[(yy * W + xx) * img.comp + k];
          nc[y * W + x] = 1;
          break;
        }
      }
    cov.swap(nc);
    img.px.swap(px);
  }
  if (coverage) *coverage = cov;
}

glm::vec3 srgb(glm::vec3 lin) {
  return glm::vec3(std::pow(std::max(lin.x, 0.0f), 1.0f / 2.2f), std::pow(std::max(lin.y, 0.0f), 1.0f / 2.2f),
                   std::pow(std::max(lin.z, 0.0f), 1.0f / 2.2f));
}

}  // namespace

Textures makeTextures(const Head& h, const Flat& fl, const std::vector<glm::vec3>& pos,
                      const std::vector<glm::vec3>& nrm, const std::vector<glm::vec4>& tan) {
  (void)pos;
  Textures out;
  Landmarks L = findLandmarks(h);
  std::vector<float> lip(fl.topo.size());
  for (std::size_t i = 0; i < fl.topo.size(); ++i) lip[i] = lipMask(h, fl.topo[i]);
  auto P = [&](const unsigned* t, glm::vec3 b) {
    return b.x * h.surf.P[fl.topo[t[0]]] + b.y * h.surf.P[fl.topo[t[1]]] + b.z * h.surf.P[fl.topo[t[2]]];
  };
  // Skin colour (linear), with lips and brows.
  {
    Image img{2048, 2048, 3, std::vector<unsigned char>(2048 * 2048 * 3, 0)};
    bake(img, fl, [&](int part, const unsigned* t, glm::vec3 b) {
      glm::vec3 p = P(t, b);
      if (part == kCavity) return srgb(glm::vec3(0.12f, 0.035f, 0.035f));
      float n1 = valueNoise(p * 6.0f), n2 = valueNoise(p * 25.0f + 3.0f), n3 = valueNoise(p * 90.0f + 7.0f);
      glm::vec3 base(0.58f, 0.36f, 0.27f);
      base *= 0.93f + 0.1f * n1 + 0.05f * n2 + 0.03f * n3;
      // Redder cheeks, nose and ears; bluish beard shadow; darker under the eyes.
      float cheek = std::exp(-std::pow((std::abs(p.x) - 0.45f) / 0.18f, 2.0f) - std::pow((p.y - 6.85f) / 0.22f, 2.0f)) *
                    smoothstep(1.2f, 1.7f, p.z);
      float nose = std::exp(-std::pow(p.x / 0.12f, 2.0f) - std::pow((p.y - 6.95f) / 0.15f, 2.0f)) * smoothstep(2.0f, 2.3f, p.z);
      base = mixc(base, glm::vec3(0.62f, 0.28f, 0.24f), 0.45f * cheek + 0.35f * nose);
      float beard = smoothstep(6.75f, 6.45f, p.y) * smoothstep(0.9f, 1.3f, p.z) * (1.0f - smoothstep(5.95f, 6.1f, p.y) * 0.0f);
      base = mixc(base, glm::vec3(0.45f, 0.33f, 0.30f), 0.25f * beard);
      float under = std::exp(-std::pow((std::abs(p.x) - 0.31f) / 0.12f, 2.0f) - std::pow((p.y - 7.12f) / 0.06f, 2.0f));
      base = mixc(base, glm::vec3(0.45f, 0.28f, 0.25f), 0.3f * under);
      // Lips.
      float lm = b.x * lip[t[0]] + b.y * lip[t[1]] + b.z * lip[t[2]];
      float lipT = smoothstep(0.45f, 0.8f, lm) * smoothstep(0.35f, 0.5f, std::abs(p.x) < 0.3f ? 1.0f : 0.0f);
      base = mixc(base, glm::vec3(0.50f, 0.17f, 0.16f) * (0.95f + 0.1f * n3), lipT);
      // Eyebrows: short strokes along the brow direction.
      float bm = browMask(p);
      if (bm > 0) {
        float hair = browHair(p);
        base = mixc(base, glm::vec3(0.36f, 0.25f, 0.19f), 0.3f * bm);
        base = mixc(base, glm::vec3(0.05f, 0.033f, 0.024f), smoothstep(0.05f, 0.7f, bm) * hair);
      }
      return srgb(base);
    });
    out.skin = encodePng(img);
  }
  out.eye = encodePng(eyeImage(L.eyeRadius));
  // Wrinkle normal maps: height fields h(p) (decimetres) turned into tangent-space normals.
  struct Wr {
    std::string target;
    std::function<float(glm::vec3)> height;
  };
  const glm::vec3 bi = L.browInner, bo = L.browOuter;
  auto side = [](int s, glm::vec3 p) { return smoothstep(-0.03f, 0.03f, s * p.x); };
  std::vector<Wr> wr;
  for (int s : {1, -1}) {
    const std::string S = s > 0 ? "_L" : "_R";
    wr.push_back({"AU1" + S, [=](glm::vec3 p) {
                    float m = std::exp(-std::pow((s * p.x - 0.1f) / 0.2f, 2.0f)) * smoothstep(bi.y + 0.08f, bi.y + 0.18f, p.y) *
                              (1.0f - smoothstep(bi.y + 0.5f, bi.y + 0.75f, p.y)) * side(s, p);
                    return m * 0.004f * std::sin(2.0f * kPi * (p.y - bi.y) / 0.1f);
                  }});
    wr.push_back({"AU2" + S, [=](glm::vec3 p) {
                    float x = s * p.x;
                    float m = std::exp(-std::pow((x - 0.42f) / 0.17f, 2.0f)) * smoothstep(bo.y + 0.12f, bo.y + 0.22f, p.y) *
                              (1.0f - smoothstep(bo.y + 0.5f, bo.y + 0.7f, p.y)) * side(s, p);
                    float arch = 0.15f * (x - 0.4f) * (x - 0.4f);
                    return m * 0.004f * std::sin(2.0f * kPi * (p.y + arch - bo.y) / 0.1f);
                  }});
    wr.push_back({"AU4" + S, [=](glm::vec3 p) {
                    float x = s * p.x;
                    float m = smoothstep(0.0f, 0.02f, x) * (1.0f - smoothstep(0.09f, 0.13f, x)) *
                              std::exp(-std::pow((p.y - bi.y + 0.02f) / 0.1f, 2.0f));
                    return m * 0.005f * std::sin(2.0f * kPi * (x - 0.015f) / 0.055f);
                  }});
    wr.push_back({"AU6" + S, [=](glm::vec3 p) {
                    glm::vec2 c(0.64f * s, L.eye.y - 0.01f);
                    glm::vec2 d(p.x - c.x, p.y - c.y);
                    float r = glm::length(d);
                    float m = smoothstep(0.04f, 0.09f, r) * (1.0f - smoothstep(0.22f, 0.32f, r)) * smoothstep(0.0f, 0.05f, s * d.x);
                    float th = std::atan2(d.y, s * d.x);
                    return m * 0.003f * std::sin(th * 14.0f + r * 8.0f);
                  }});
    wr.push_back({"AU9" + S, [=](glm::vec3 p) {
                    float x = s * p.x;
                    float m = (1.0f - smoothstep(0.12f, 0.2f, x)) * smoothstep(-0.02f, 0.02f, x) *
                              std::exp(-std::pow((p.y - 7.15f) / 0.1f, 2.0f)) * smoothstep(1.9f, 2.1f, p.z);
                    return m * 0.0035f * std::sin(2.0f * kPi * (p.y - 7.1f + 0.3f * x * x) / 0.06f);
                  }});
  }
  for (const Wr& w : wr) {
    Image img{512, 512, 3, std::vector<unsigned char>(512 * 512 * 3, 0)};
    bake(img, fl, [&](int part, const unsigned* t, glm::vec3 b) {
      if (part == kCavity) return glm::vec3(0.5f, 0.5f, 1.0f);
      glm::vec3 p = P(t, b);
      const float e = 0.003f;
      glm::vec3 g((w.height(p + glm::vec3(e, 0, 0)) - w.height(p - glm::vec3(e, 0, 0))) / (2 * e),
                  (w.height(p + glm::vec3(0, e, 0)) - w.height(p - glm::vec3(0, e, 0))) / (2 * e),
                  (w.height(p + glm::vec3(0, 0, e)) - w.height(p - glm::vec3(0, 0, e))) / (2 * e));
      glm::vec3 n = glm::normalize(b.x * nrm[t[0]] + b.y * nrm[t[1]] + b.z * nrm[t[2]]);
      glm::vec4 t4 = b.x * tan[t[0]] + b.y * tan[t[1]] + b.z * tan[t[2]];
      glm::vec3 T = glm::vec3(t4);
      T = glm::normalize(T - n * glm::dot(n, T));
      glm::vec3 B = glm::cross(n, T) * (t4.w < 0 ? -1.0f : 1.0f);
      glm::vec3 ts = glm::normalize(glm::vec3(-glm::dot(g, T), -glm::dot(g, B), 1.0f));
      return 0.5f * ts + 0.5f;
    });
    out.wrinkles.emplace_back(w.target, encodePng(img));
  }
  return out;
}

}  // namespace facegen

namespace facegen {

void classifyFaces(Head& h) {
  Surf& s = h.surf;
  const glm::vec3 mouth(0.0f, 6.62f, 1.05f);
  for (Surf::Face& f : s.F) {
    if (f.part != kSkin) continue;
    const int k = f.v[2] == f.v[3] ? 3 : 4;
    glm::vec3 c(0.0f);
    float lm = 0;
    for (int i = 0; i < k; ++i) {
      c += s.P[f.v[i]];
      lm += lipMask(h, f.v[i]);
    }
    c /= float(k);
    lm /= float(k);
    glm::vec3 n = glm::cross(s.P[f.v[1]] - s.P[f.v[0]], s.P[f.v[2]] - s.P[f.v[0]]);
    if (glm::length(n) > 0) n = glm::normalize(n);
    glm::vec3 toM = mouth - c;
    const bool nearMouth = std::abs(c.x) < 0.45f && c.y > 6.2f && c.y < 7.0f && c.z < 1.75f && c.z > 0.2f;
    if (nearMouth && glm::dot(n, toM) > 0.0f && c.z < 1.45f && lm < 0.6f) f.part = kCavity;
    else if (lm > 0.55f && std::abs(c.x) < 0.32f) f.part = kLips;
    else if (browMask(c) > 0.3f) f.part = kBrows;
  }
}

}  // namespace facegen
