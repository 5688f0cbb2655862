// How the surface shader lights a primitive, chosen from its material's name:
// glTF has no notion of skin or eyes. The list exists once, here: the shader
// gets its SHADING_* constants from shadingDefines(), C++ uses the enum.
#pragma once

#include <string>

#include "model/model.hpp"

namespace facsrig::render {

enum class Shading : int {
  Skin = 0,           // wrap diffuse per channel, light bleeding through
  Generic = 1,        // plain Lambert and Blinn-Phong
  Eye = 2,            // sclera and iris: wet sheen and a catch light
  Cornea = 3,         // clear: reflections only, alpha from Fresnel
  MouthInterior = 4,  // teeth, tongue, gums, cavity, sockets: dimmed, little specular
  Hair = 5,           // lashes, hair, beards: soft wrap, faint specular
  ShadowOverlay = 6,  // unlit eye occlusion and blend: colour and alpha as given
};

// "#define SHADING_SKIN 0\n..." for the GLSL source, one line per Shading.
std::string shadingDefines();

struct MaterialShading {
  Shading shading = Shading::Generic;
  float occlusion = 1.0f;  // ambient and direct light scale (mouth interior parts)
  bool mouth = false;      // inside the mouth: darkens with depth behind the teeth
};
// From the material name (default head: skin, lips, skin_head, sclera, iris,
// lacrimal_fluid, eye_blend, eye_occlusion, eye_socket, teeth, gums, tongue,
// mouth_cavity, eyelashes); null or an unknown name is shaded generically.
MaterialShading shadingOf(const model::Material* m);

}  // namespace facsrig::render
