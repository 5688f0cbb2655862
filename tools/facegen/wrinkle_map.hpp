// The head's wrinkle map (docs/face.md "Wrinkle map"): every crease the
// brows, nose, eyes and smile make, as shallow troughs with soft shoulders
// drawn in the neutral face's (x, y) (cm, from the landmarks), baked at full
// depth into one tangent-space normal map in ICT's face uv layout; and the
// regions that fade them in, each a smooth per-vertex mask driven by a few
// morph targets (left and right apart, so each side wrinkles with its own).
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "bake.hpp"
#include "face_input.hpp"
#include "glb.hpp"

namespace facegen {

struct Crease {
  std::vector<glm::vec2> line;  // polyline in the face's (x, y), cm
  float width = 0.07f;          // trough half-width scale, cm
  float depth = 0.04f;          // cm at full depth
  float breaks = -1.0f;         // >= 0: noise seed that breaks the line and varies its depth
};
std::vector<Crease> headCreases(const FaceFrame& fr);

// Height of the creased skin at q (cm; < 0 in a trough, a little > 0 on its
// shoulders, 0 far away). Tapers to 0 at each crease's ends.
float creaseHeight(const std::vector<Crease>& creases, glm::vec2 q);

// The map's texel: R, G = crease slope along t.gu, t.gv (128 flat, 128 +/- 127
// for a slope of +/- 1), B = the normal's z (for viewers).
glm::vec4 wrinkleTexel(const std::vector<Crease>& creases, const Texel& t);

struct WrinkleRegionSpec {
  std::string name;
  std::vector<std::pair<std::string, float>> targets;  // target name, gain
};
// The regions (name and drivers; the six _L ones first) and each one's mask
// at a neutral point p (cm) with normal n.
std::vector<WrinkleRegionSpec> headWrinkleRegions();
float regionMask(const FaceFrame& fr, std::size_t region, glm::vec3 p, glm::vec3 n);

// Bakes the map (face uv tile, 1024 x 1024) and writes mesh 0's
// extras.wrinkleMap with one sparse float mask accessor per region, over the
// face part's render vertices. Returns the PNG's bytes.
std::size_t addWrinkleMap(GlbBuilder& g, const FaceInput& in, const FaceFrame& fr, const Layout& lay,
                          const std::vector<glm::vec3>& objNormals);

}  // namespace facegen
