#include "render/shaders.hpp"

namespace facsrig::render::shaders {

const char* const kSurfaceVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aUv;
layout(location = 3) in vec4 aTangent;
layout(location = 4) in float aWrinkle;  // wrinkle amount (0 when the attribute is off)
uniform mat4 uModel;
uniform mat3 uNormalMatrix;
uniform mat4 uViewProjection;
out vec3 vWorld;
out vec3 vNormal;
out vec2 vUv;
out vec4 vTangent;
out float vWrinkle;
void main() {
  vec4 world = uModel * vec4(aPosition, 1.0);
  vWorld = world.xyz;
  vNormal = uNormalMatrix * aNormal;
  vTangent = vec4(mat3(uModel) * aTangent.xyz, aTangent.w);
  vUv = aUv;
  vWrinkle = aWrinkle;
  gl_Position = uViewProjection * world;
}
)";

// Compiled once per material variant (surface_programs.cpp): the prefix
// defines SHADING (one of the SHADING_* constants from shading.hpp),
// HAS_BASE_TEXTURE, HAS_NORMAL_TEXTURE, WRINKLE_MAP (0/1) and, for masked
// parts, ALPHA_MASK. Choosing with the preprocessor, not with uniforms,
// matters on llvmpipe: it runs both sides of every branch with a lane
// mask, so a uniform `if` costs what its body costs on every pixel.
// Lighting is in linear space with three lights (key, fill, rim) and a sky /
// ground ambient; skin uses per-channel wrap diffuse (red light travels
// further under the skin) and a Schlick-weighted Blinn-Phong lobe.
const char* const kSurfaceFragment = R"(
in vec3 vWorld;
in vec3 vNormal;
in vec2 vUv;
in vec4 vTangent;
in float vWrinkle;
out vec4 fragColor;
uniform vec4 uBaseColor;
uniform sampler2D uBaseTexture;
uniform sampler2D uNormalTexture;
uniform float uNormalScale;
uniform sampler2D uWrinkleMap;
uniform float uShininess;     // Blinn-Phong exponent from the roughness, times log2(e)
uniform float uSpecularNorm;  // (shininess + 8) / 8pi
uniform float uOcclusion;
uniform vec3 uEmissive;
uniform float uAlphaCutoff;
uniform vec3 uCameraPosition;
uniform vec3 uLightDirection[3];
uniform vec3 uLightColor[3];
uniform vec3 uSky;
uniform vec3 uCatchLight;
uniform vec3 uGround;
// Mouth parts: depth behind the front of the teeth, as a fraction of the
// mouth's depth, is dot(xyz, world) + w (all zero: no darkening).
uniform vec4 uMouthDepth;

vec3 normalMapped(vec3 n) {
#if HAS_NORMAL_TEXTURE
  vec3 t = vTangent.xyz - n * dot(n, vTangent.xyz);
  if (dot(t, t) < 1e-8) return n;  // no tangent, or one along the normal: no frame
  t = normalize(t);
  vec3 b = cross(n, t) * (vTangent.w < 0.0 ? -1.0 : 1.0);
  vec3 m = texture(uNormalTexture, vUv).xyz * 2.0 - 1.0;
  m.xy *= uNormalScale;
  return normalize(t * m.x + b * m.y + n * max(m.z, 0.05));
#else
  return n;
#endif
}

// The wrinkle map holds crease slopes along the surface directions in which
// u and v grow (facegen bakes them so; 128 is flat), faded by the vertex
// amount. Those directions come from screen derivatives of position and uv
// (a cotangent frame), so no tangents are needed; one texture tap.
vec3 wrinkled(vec3 n) {
#if WRINKLE_MAP
  vec3 dp1 = dFdx(vWorld), dp2 = dFdy(vWorld);
  vec2 duv1 = dFdx(vUv), duv2 = dFdy(vUv);
  vec3 c1 = cross(dp2, n), c2 = cross(n, dp1);
  vec3 gu = c1 * duv1.x + c2 * duv2.x;
  vec3 gv = c1 * duv1.y + c2 * duv2.y;
  vec2 s = (texture(uWrinkleMap, vUv).xy * (255.0 / 127.0) - 128.0 / 127.0) * vWrinkle;
  return normalize(n + s.x * gu * inversesqrt(max(dot(gu, gu), 1e-30)) + s.y * gv * inversesqrt(max(dot(gv, gv), 1e-30)));
#else
  return n;
#endif
}

// The three lights: diffuse (wrapped on skin and hair) and Blinn-Phong specular.
void lightSum(vec3 n, vec3 v, out vec3 diffuse, out vec3 specular) {
  diffuse = vec3(0.0);
  specular = vec3(0.0);
  for (int i = 0; i < 3; ++i) {
    vec3 l = uLightDirection[i];
    float nl = dot(n, l);
#if SHADING == SHADING_SKIN
    // Wrap lighting per channel: a soft terminator that warms toward red.
    // Red at 0.55 drew a pink band along the shaded jaw, where only red was lit.
    const vec3 w = vec3(0.42, 0.30, 0.25);
    vec3 d = clamp((vec3(nl) + w) / ((1.0 + w) * (1.0 + w)), 0.0, 1.0);
#elif SHADING == SHADING_HAIR
    vec3 d = vec3(clamp((nl + 0.5) / 2.25, 0.0, 1.0));
#else
    vec3 d = vec3(max(nl, 0.0));
#endif
    diffuse += d * uLightColor[i];
    // No branch on nl: llvmpipe runs both sides of it anyway, under a mask.
    vec3 h = normalize(l + v);
    // pow(nh, shininess) as exp(shininess * (nh - 1)): one exp2 instead of
    // exp2 and log2; the lobe is the same within a few per cent.
    float s = exp2(uShininess * (max(dot(n, h), 0.0) - 1.0)) * uSpecularNorm;
    specular += uLightColor[i] * (s * max(nl, 0.0));
  }
}

// Filmic tone curve (Narkowicz ACES fit) with half its toe, then display gamma.
vec3 toDisplay(vec3 linear) {
  vec3 c = linear * 0.8;
  vec3 aces = (c * (2.51 * c + 0.03)) / (c * (2.43 * c + 0.59) + 0.14);
  // The fit's toe darkens what is dark by up to 4x: the three deepest Monk
  // tones rendered at 0.5 of their swatches where the light ones render at
  // 0.8, their shadows crushed to black. Below c = 0.2223 the curve is
  // halfway to its tangent from the origin (slope 1.50284, touching at that
  // point, so the curve stays smooth and rising).
  c = clamp(mix(aces, c * 1.50284, 0.5 * step(c, vec3(0.222253))), 0.0, 1.0);
  // Display gamma 1/2.2 as a least-squares fit in c, c^1/2 and c^1/4 (within
  // one 8-bit level): two square roots instead of exp2 and log2 per channel.
  vec3 s1 = sqrt(c), s2 = sqrt(s1);
  return clamp(-0.05115982 * c + 0.955033113 * s1 + 0.095506765 * s2, 0.0, 1.0);
}

void main() {
  vec4 base = uBaseColor;
#if HAS_BASE_TEXTURE
  base *= texture(uBaseTexture, vUv);
#endif
#ifdef ALPHA_MASK
  // Only the masked variant has a discard, so opaque parts keep early depth tests.
  if (base.a < uAlphaCutoff) discard;
#endif
#if SHADING == SHADING_SHADOW_OVERLAY
  fragColor = base;  // unlit: colour and alpha as given
#else
  vec3 albedo = base.rgb;
  vec3 n = normalize(vNormal);
  vec3 v = normalize(uCameraPosition - vWorld);
#if SHADING != SHADING_CORNEA
  if (!gl_FrontFacing) n = -n;  // back faces of double-sided parts
  // Where a fold turns the interpolated normal away from the eye on a face
  // that looks at it (the jaw line), the normal is laid along the view's
  // edge; flipped, it caught the key light as a one-pixel sparkle.
  // |n - 1.01 away v|^2 = 1 - 0.9999 away^2 for unit n and v: no dot product.
  float away = min(dot(n, v), 0.0);
  n = (n - v * (away * 1.01)) * inversesqrt(1.0 - 0.9999 * away * away);
#endif
  n = wrinkled(normalMapped(n));
  float nv = max(dot(n, v), 0.0);
#if SHADING == SHADING_EYE || SHADING == SHADING_CORNEA
  const float f0 = 0.04;
#else
  const float f0 = 0.028;
#endif
  float r1 = 1.0 - nv, r2 = r1 * r1;
  float fresnel = f0 + (1.0 - f0) * (r2 * r2 * r1);  // Schlick, (1 - nv)^5 by multiplies
  vec3 diffuse, specular;
  lightSum(n, v, diffuse, specular);
#if SHADING == SHADING_EYE || SHADING == SHADING_CORNEA
  // The wet highlight: a catch light near the camera reflected by the cornea,
  // as a portrait photographer's key gives.
  vec3 hc = normalize(uCatchLight + v);
  specular += uLightColor[0] * pow(max(dot(n, hc), 0.0), 400.0) * 6.0;
#endif
#if SHADING == SHADING_CORNEA
  // Cornea: clear, only reflections; alpha follows the Fresnel term.
  vec3 refl = mix(uGround, uSky, reflect(-v, n).y * 0.5 + 0.5);
  vec3 color = specular * fresnel * 4.0 + refl * fresnel;
  float alpha = clamp(base.a + fresnel + dot(specular, vec3(0.3)) * 0.5, 0.0, 1.0);
  fragColor = vec4(color / max(alpha, 1e-3), alpha);
#else
  vec3 ambient = mix(uGround, uSky, n.y * 0.5 + 0.5);
#if SHADING == SHADING_HAIR
  const float specScale = 0.15;
#elif SHADING == SHADING_MOUTH_INTERIOR
  const float specScale = 0.4;
#else
  const float specScale = 1.0;
#endif
  float occlusion = uOcclusion;
#if SHADING == SHADING_MOUTH_INTERIOR
  // Little light reaches into the mouth: the teeth's fronts catch it, the
  // tongue's back and the throat fall dark, as in a photograph.
  occlusion *= mix(1.0, 0.1, smoothstep(0.0, 0.35, dot(uMouthDepth.xyz, vWorld) + uMouthDepth.w));
#endif
  vec3 color = albedo * (diffuse + ambient) * occlusion + specular * fresnel * specScale * occlusion;
#if SHADING == SHADING_SKIN
  color += albedo * vec3(0.9, 0.3, 0.2) * 0.04 * occlusion;  // light bleeding through
#endif
#if SHADING == SHADING_EYE
  color += mix(uGround, uSky, reflect(-v, n).y * 0.5 + 0.5) * fresnel * 0.8;  // wet sheen
#endif
  color += uEmissive;
  fragColor = vec4(color, base.a);
#endif
  fragColor.rgb = toDisplay(fragColor.rgb);
#endif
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
// The window uses this pass; offscreen frames, read back anyway, get the
// same filter in memory (image/fxaa.cpp): change both together.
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

// The window's copy of its frame: one texture tap per pixel, at the pixel's
// centre, with the texture's filter (nearest at full size, bilinear from a
// render-scaled frame: the blit's sampling coordinates either way). On
// llvmpipe a draw this plain takes a faster path than a blit into the
// window's other pixel format.
const char* const kCopyFragment = R"(#version 330 core
out vec4 fragColor;
uniform sampler2D uImage;
uniform vec2 uInvSize;
void main() { fragColor = texture(uImage, gl_FragCoord.xy * uInvSize); }
)";

}  // namespace facsrig::render::shaders
