// The surface shader's variants: one program per material kind (shading,
// alpha mask, which textures, whether the wrinkle map is active), so each
// material runs only the code it needs. On llvmpipe a uniform branch costs
// both of its sides on every pixel; a preprocessor choice costs nothing.
#pragma once

#include <map>
#include <string>

#include "render/gl_api.hpp"
#include "render/shading.hpp"

namespace facsrig::render {

struct SurfaceVariant {
  Shading shading = Shading::Generic;
  bool masked = false;         // alpha-masked: the only variant with a discard
  bool baseTexture = false;    // samples the base colour texture
  bool normalTexture = false;  // samples the normal map
  bool wrinkleMap = false;     // samples the wrinkle map (one tap; only while a wrinkle shows)
  int key() const;
};

// Uniforms of every variant (a variant that does not use one gets -1).
enum SurfaceUniform {
  kModel, kNormalMatrix, kViewProjection, kBaseColor, kNormalScale, kShininess, kSpecularNorm,
  kOcclusion, kEmissive, kAlphaCutoff, kCameraPos, kLightDir, kLightColor, kSky, kGround, kCatchLight,
  kMouthDepth, kSurfaceUniformCount
};
// Texture units: base colour, normal map, wrinkle map.
constexpr int kBaseUnit = 0, kNormalUnit = 1, kWrinkleUnit = 2;

struct SurfaceProgram {
  unsigned id = 0;
  int loc[kSurfaceUniformCount] = {};
};

class SurfacePrograms {
 public:
  explicit SurfacePrograms(const GlApi& gl) : gl_(gl) {}
  ~SurfacePrograms();
  SurfacePrograms(const SurfacePrograms&) = delete;
  SurfacePrograms& operator=(const SurfacePrograms&) = delete;

  // Compiles `v` unless it is there; false with the GL log in *error.
  bool prepare(const SurfaceVariant& v, std::string* error);
  // The prepared program of `v`, or null.
  const SurfaceProgram* find(const SurfaceVariant& v) const;
  // Every prepared program (per-frame uniforms such as the lights).
  template <class F>
  void forEach(F f) const {
    for (const auto& [key, p] : programs_) f(p);
  }

 private:
  const GlApi& gl_;
  std::map<int, SurfaceProgram> programs_;
};

}  // namespace facsrig::render
