#include "render/shading.hpp"

#include <cctype>

namespace facsrig::render {

namespace {

struct ShadingName {
  Shading shading;
  const char* define;
};
constexpr ShadingName kShadingNames[] = {
    {Shading::Skin, "SHADING_SKIN"},     {Shading::Generic, "SHADING_GENERIC"},
    {Shading::Eye, "SHADING_EYE"},       {Shading::Cornea, "SHADING_CORNEA"},
    {Shading::MouthInterior, "SHADING_MOUTH_INTERIOR"}, {Shading::Hair, "SHADING_HAIR"},
    {Shading::ShadowOverlay, "SHADING_SHADOW_OVERLAY"},
};

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}
bool has(const std::string& s, const char* w) { return s.find(w) != std::string::npos; }

}  // namespace

std::string shadingDefines() {
  std::string out;
  for (const ShadingName& s : kShadingNames)
    out += std::string("#define ") + s.define + " " + std::to_string(int(s.shading)) + "\n";
  return out;
}

MaterialShading shadingOf(const model::Material* m) {
  if (!m) return {};
  const std::string n = lower(m->name);
  // First match wins: "eye_occlusion" is an overlay and "eye_socket" mouth-like, not an eye.
  if (has(n, "cornea")) return {Shading::Cornea, 1.0f};
  if (has(n, "occlusion") || has(n, "eye_blend") || has(n, "lacrimal")) return {Shading::ShadowOverlay, 1.0f};
  if (has(n, "lash") || has(n, "hair") || has(n, "beard")) return {Shading::Hair, 1.0f};
  if (has(n, "teeth") || has(n, "tooth")) return {Shading::MouthInterior, 0.75f, true};
  if (has(n, "tongue")) return {Shading::MouthInterior, 0.4f, true};
  if (has(n, "socket") && has(n, "eye")) return {Shading::MouthInterior, 0.6f};
  if (has(n, "gum")) return {Shading::MouthInterior, 0.45f, true};
  if (has(n, "cavity") || has(n, "mouth")) return {Shading::MouthInterior, 0.4f, true};
  if (has(n, "eye") || has(n, "iris") || has(n, "sclera") || has(n, "pupil")) return {Shading::Eye, 1.0f};
  if (has(n, "skin") || has(n, "lip") || has(n, "brow") || has(n, "face") || has(n, "head") || has(n, "body"))
    return {Shading::Skin, 1.0f};
  return {};
}

}  // namespace facsrig::render
