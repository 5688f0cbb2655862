#include "render/shaders.hpp"

namespace facsrig::render::shaders {

const char* const kSurfaceVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aUv;
layout(location = 3) in vec4 aTangent;
uniform mat4 uModel;
uniform mat3 uNormalMatrix;
uniform mat4 uViewProjection;
out vec3 vWorld;
out vec3 vNormal;
out vec2 vUv;
out vec4 vTangent;
void main() {
  vec4 world = uModel * vec4(aPosition, 1.0);
  vWorld = world.xyz;
  vNormal = uNormalMatrix * aNormal;
  vTangent = vec4(mat3(uModel) * aTangent.xyz, aTangent.w);
  vUv = aUv;
  gl_Position = uViewProjection * world;
}
)";

// uShading is one of the SHADING_* constants the renderer prepends from its
// Shading enum (shading.hpp: skin, generic, eye, cornea, mouth interior, hair,
// unlit shadow overlay).
// Lighting is in linear space with three lights (key, fill, rim) and a sky /
// ground ambient; skin uses per-channel wrap diffuse (red light travels
// further under the skin) and a Schlick-weighted Blinn-Phong lobe.
const char* const kSurfaceFragment = R"(
in vec3 vWorld;
in vec3 vNormal;
in vec2 vUv;
in vec4 vTangent;
out vec4 fragColor;
uniform int uShading;
uniform vec4 uBaseColor;
uniform int uHasBaseTexture;
uniform sampler2D uBaseTexture;
uniform int uHasNormalTexture;
uniform sampler2D uNormalTexture;
uniform float uNormalScale;
uniform int uWrinkleCount;
uniform sampler2D uWrinkle0;
uniform sampler2D uWrinkle1;
uniform sampler2D uWrinkle2;
uniform sampler2D uWrinkle3;
uniform float uWrinkleWeight[4];
uniform float uRoughness;
uniform float uOcclusion;
uniform vec3 uEmissive;
uniform float uAlphaCutoff;
uniform vec3 uCameraPosition;
uniform vec3 uLightDirection[3];
uniform vec3 uLightColor[3];
uniform vec3 uSky;
uniform vec3 uCatchLight;
uniform vec3 uGround;

vec3 wrinkled(vec3 n) {
  if (uHasNormalTexture == 0 && uWrinkleCount == 0) return n;
  vec3 t = vTangent.xyz;
  if (dot(t, t) < 1e-8) return n;
  t = normalize(t - n * dot(n, t));
  vec3 b = cross(n, t) * (vTangent.w < 0.0 ? -1.0 : 1.0);
  vec3 m = vec3(0.0, 0.0, 1.0);
  if (uHasNormalTexture != 0) {
    m = texture(uNormalTexture, vUv).xyz * 2.0 - 1.0;
    m.xy *= uNormalScale;
  }
  // Each wrinkle map is a tangent-space normal faded in by its target's weight.
  if (uWrinkleCount > 0) m.xy += (texture(uWrinkle0, vUv).xy * 2.0 - 1.0) * uWrinkleWeight[0];
  if (uWrinkleCount > 1) m.xy += (texture(uWrinkle1, vUv).xy * 2.0 - 1.0) * uWrinkleWeight[1];
  if (uWrinkleCount > 2) m.xy += (texture(uWrinkle2, vUv).xy * 2.0 - 1.0) * uWrinkleWeight[2];
  if (uWrinkleCount > 3) m.xy += (texture(uWrinkle3, vUv).xy * 2.0 - 1.0) * uWrinkleWeight[3];
  return normalize(t * m.x + b * m.y + n * max(m.z, 0.05));
}

void main() {
  vec4 base = uBaseColor;
  if (uHasBaseTexture != 0) base *= texture(uBaseTexture, vUv);
#ifdef ALPHA_MASK
  // Only the masked variant has a discard, so opaque parts keep early depth tests.
  if (base.a < uAlphaCutoff) discard;
#endif
  vec3 albedo = base.rgb;
  vec3 n = normalize(vNormal);
  vec3 v = normalize(uCameraPosition - vWorld);
  if (dot(n, v) < 0.0 && uShading != SHADING_CORNEA) n = -n;  // back faces of double-sided parts
  n = wrinkled(n);
  float nv = max(dot(n, v), 0.0);
  float rough = clamp(uRoughness, 0.04, 1.0);
  float shininess = 2.0 / (rough * rough * rough * rough) - 2.0;
  float f0 = uShading == SHADING_EYE || uShading == SHADING_CORNEA ? 0.04 : 0.028;
  float fresnel = f0 + (1.0 - f0) * pow(1.0 - nv, 5.0);
  vec3 diffuse = vec3(0.0);
  vec3 specular = vec3(0.0);
  for (int i = 0; i < 3; ++i) {
    vec3 l = uLightDirection[i];
    float nl = dot(n, l);
    vec3 d;
    if (uShading == SHADING_SKIN) {
      // Wrap lighting per channel: a soft terminator that warms toward red.
      vec3 w = vec3(0.55, 0.32, 0.25);
      d = clamp((vec3(nl) + w) / ((1.0 + w) * (1.0 + w)), 0.0, 1.0);
    } else if (uShading == SHADING_HAIR) {
      d = vec3(clamp((nl + 0.5) / 2.25, 0.0, 1.0));
    } else {
      d = vec3(max(nl, 0.0));
    }
    diffuse += d * uLightColor[i];
    if (nl > 0.0) {
      vec3 h = normalize(l + v);
      float s = pow(max(dot(n, h), 0.0), shininess) * (shininess + 8.0) / 25.13;
      specular += uLightColor[i] * s * nl;
    }
  }
  if (uShading == SHADING_EYE || uShading == SHADING_CORNEA) {
    // The wet highlight: a catch light near the camera reflected by the cornea,
    // as a portrait photographer's key gives.
    vec3 h = normalize(uCatchLight + v);
    specular += uLightColor[0] * pow(max(dot(n, h), 0.0), 400.0) * 6.0;
  }
  vec3 ambient = mix(uGround, uSky, n.y * 0.5 + 0.5);
  vec3 color;
  float alpha = base.a;
  if (uShading == SHADING_SHADOW_OVERLAY) {
    fragColor = base;
    return;
  }
  if (uShading == SHADING_CORNEA) {
    // Cornea: clear, only reflections; alpha follows the Fresnel term.
    vec3 refl = mix(uGround, uSky, reflect(-v, n).y * 0.5 + 0.5);
    color = specular * fresnel * 4.0 + refl * fresnel;
    alpha = clamp(base.a + fresnel + dot(specular, vec3(0.3)) * 0.5, 0.0, 1.0);
    fragColor = vec4(color / max(alpha, 1e-3), alpha);
  } else {
    float occlusion = uOcclusion;
    float specScale = uShading == SHADING_HAIR ? 0.15 : (uShading == SHADING_MOUTH_INTERIOR ? 0.4 : 1.0);
    color = albedo * (diffuse + ambient) * occlusion + specular * fresnel * specScale * occlusion;
    if (uShading == SHADING_SKIN) color += albedo * vec3(0.9, 0.3, 0.2) * 0.04 * occlusion;  // light bleeding through
    if (uShading == SHADING_EYE) color += mix(uGround, uSky, reflect(-v, n).y * 0.5 + 0.5) * fresnel * 0.8;  // wet sheen
    color += uEmissive;
    fragColor = vec4(color, alpha);
  }
  // Filmic tone curve (Narkowicz ACES fit), then display gamma.
  vec3 c = fragColor.rgb * 0.8;
  c = clamp((c * (2.51 * c + 0.03)) / (c * (2.43 * c + 0.59) + 0.14), 0.0, 1.0);
  fragColor.rgb = pow(c, vec3(1.0 / 2.2));
}
)";

const char* const kFullscreenVertex = R"(#version 330 core
out vec2 vUv;
void main() {
  // One triangle covering the screen, no vertex buffer needed.
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  vUv = p;
  gl_Position = vec4(p * 2.0 - 1.0, 1.0, 1.0);
}
)";

// A calm, neutral studio backdrop: a soft vertical gradient with a light vignette.
const char* const kBackgroundFragment = R"(#version 330 core
in vec2 vUv;
out vec4 fragColor;
uniform vec3 uTop;
uniform vec3 uBottom;
void main() {
  vec3 c = mix(uBottom, uTop, smoothstep(0.0, 1.0, vUv.y));
  vec2 d = vUv - vec2(0.5, 0.55);
  c *= 1.0 - 0.25 * dot(d, d);
  fragColor = vec4(c, 1.0);
}
)";

// A cheap edge-directed antialiasing filter (FXAA-like, sized for llvmpipe
// where every texture tap costs): five unfiltered taps find local contrast
// and the edge direction; edge pixels blend toward their neighbours across
// the edge, in proportion to the contrast. Flat areas are left untouched.
const char* const kFxaaFragment = R"(#version 330 core
out vec4 fragColor;
uniform sampler2D uImage;
uniform ivec2 uSize;
float luma(vec3 c) { return dot(c, vec3(0.299, 0.587, 0.114)); }
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  ivec2 hi = uSize - 1;
  vec3 c = texelFetch(uImage, p, 0).rgb;
  vec3 n = texelFetch(uImage, min(p + ivec2(0, 1), hi), 0).rgb;
  vec3 s = texelFetch(uImage, max(p - ivec2(0, 1), ivec2(0)), 0).rgb;
  vec3 e = texelFetch(uImage, min(p + ivec2(1, 0), hi), 0).rgb;
  vec3 w = texelFetch(uImage, max(p - ivec2(1, 0), ivec2(0)), 0).rgb;
  float lc = luma(c), ln = luma(n), ls = luma(s), le = luma(e), lw = luma(w);
  float lo = min(lc, min(min(ln, ls), min(le, lw)));
  float range = max(lc, max(max(ln, ls), max(le, lw))) - lo;
  // Second differences: which way the edge runs.
  float vertical = abs(ln + ls - 2.0 * lc);
  float horizontal = abs(le + lw - 2.0 * lc);
  vec3 across = vertical >= horizontal ? (n + s) * 0.5 : (e + w) * 0.5;
  float amount = smoothstep(0.04, 0.25, range) * 0.6;
  vec3 soft = mix(c, across, amount);
  // Keep a little of the diagonal neighbours' contribution for stair steps.
  vec3 ring = (n + s + e + w) * 0.25;
  fragColor = vec4(mix(soft, ring, amount * 0.25), 1.0);
}
)";

// The overlay: a CPU-drawn RGBA image composited over the frame.
const char* const kOverlayFragment = R"(#version 330 core
in vec2 vUv;
out vec4 fragColor;
uniform sampler2D uImage;
void main() {
  // Drawn into a viewport the size of the image; its first row is the top.
  fragColor = texture(uImage, vec2(vUv.x, 1.0 - vUv.y));
}
)";

}  // namespace facsrig::render::shaders
