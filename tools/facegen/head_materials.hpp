// The head's baked textures and its glTF materials, in the order the renderer
// draws opaque parts. Skin tone and iris colour are the defaults (--skin 4,
// --eyes brown); facsrig changes the factors at run time.
#pragma once
#include <cstddef>
#include <vector>

#include "bake.hpp"
#include "face_input.hpp"
#include "glb.hpp"

namespace facegen {

struct HeadTextures {
  int face, head, sclera, iris, irisR, occlusion, lash;  // glTF texture indices
  std::size_t bytes = 0;                                 // PNG bytes in all
};
// Bakes every texture into `g` (prints the eyelash strip count).
HeadTextures bakeHeadTextures(GlbBuilder& g, const FaceInput& in, const FaceFrame& fr,
                              const std::vector<glm::vec3>& normals);

struct HeadMaterials {
  int skin, lips, head, cavity, socket, gums, tongue, teeth, sclera, iris, irisR, cornea, lacrimal, blend, occlusion,
      lash;  // glTF material indices
};
HeadMaterials addHeadMaterials(GlbBuilder& g, const HeadTextures& t);

}  // namespace facegen
