#include "render/surface_programs.hpp"

#include "render/gl_program.hpp"
#include "render/shaders.hpp"

namespace facsrig::render {

namespace {

const char* const kUniformNames[kSurfaceUniformCount] = {
    "uModel", "uNormalMatrix", "uViewProjection", "uBaseColor", "uNormalScale", "uShininess",
    "uSpecularNorm", "uOcclusion", "uEmissive", "uAlphaCutoff", "uCameraPosition", "uLightDirection",
    "uLightColor", "uSky", "uGround", "uCatchLight", "uMouthDepth"};

std::string defines(const SurfaceVariant& v) {
  std::string d = "#version 330 core\n" + shadingDefines();
  d += "#define SHADING " + std::to_string(int(v.shading)) + "\n";
  d += "#define HAS_BASE_TEXTURE " + std::to_string(v.baseTexture ? 1 : 0) + "\n";
  d += "#define HAS_NORMAL_TEXTURE " + std::to_string(v.normalTexture ? 1 : 0) + "\n";
  d += "#define WRINKLE_MAP " + std::to_string(v.wrinkleMap ? 1 : 0) + "\n";
  if (v.masked) d += "#define ALPHA_MASK 1\n";
  return d;
}

}  // namespace

int SurfaceVariant::key() const {
  return (((int(shading) * 2 + masked) * 2 + baseTexture) * 2 + normalTexture) * 2 + wrinkleMap;
}

SurfacePrograms::~SurfacePrograms() {
  for (const auto& [key, p] : programs_) gl_.DeleteProgram(p.id);
}

bool SurfacePrograms::prepare(const SurfaceVariant& v, std::string* error) {
  if (programs_.count(v.key())) return true;
  const std::string fs = defines(v) + shaders::kSurfaceFragment;
  const std::string name = "surface (shading " + std::to_string(int(v.shading)) + (v.masked ? ", masked" : "") +
                           (v.wrinkleMap ? ", wrinkle map" : "") + ")";
  SurfaceProgram p;
  p.id = compileProgram(gl_, shaders::kSurfaceVertex, fs.c_str(), name, error);
  if (!p.id) return false;
  for (int i = 0; i < kSurfaceUniformCount; ++i) p.loc[i] = gl_.GetUniformLocation(p.id, kUniformNames[i]);
  gl_.UseProgram(p.id);
  gl_.Uniform1i(gl_.GetUniformLocation(p.id, "uBaseTexture"), kBaseUnit);
  gl_.Uniform1i(gl_.GetUniformLocation(p.id, "uNormalTexture"), kNormalUnit);
  gl_.Uniform1i(gl_.GetUniformLocation(p.id, "uWrinkleMap"), kWrinkleUnit);
  programs_.emplace(v.key(), p);
  return true;
}

const SurfaceProgram* SurfacePrograms::find(const SurfaceVariant& v) const {
  const auto it = programs_.find(v.key());
  return it == programs_.end() ? nullptr : &it->second;
}

}  // namespace facsrig::render
