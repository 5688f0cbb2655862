// Fewer triangles for the parts seen only through the lips and lids (mouth
// socket, gums, tongue, teeth, eye sockets): ICT models them as finely as the
// face, and on llvmpipe every triangle costs set-up and a 4x4 block of shading
// whether or not a pixel of it survives the depth test.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "bake.hpp"
#include "head_materials.hpp"
#include "head_triangles.hpp"

namespace facegen {

constexpr float kHiddenPartError = 0.5e-3f;  // metres: no vertex of a hidden part ends farther than 0.5 mm from it

struct SimplifiedPart {
  std::vector<std::uint32_t> triangles;
  float error = 0.0f;  // metres: surfaceDeviation of the result, at most the bound asked for
};
// Collapses edges of `triangles` (indices into `pos`, metres) while every
// vertex of the part stays within `maxError` of the new surface (measured, not
// meshoptimizer's estimate, which can be exceeded; the tolerance it is given
// shrinks until the measure holds). The result uses a subset of the same
// vertices, so morph targets, uvs and masks stay valid; vertices on an open
// edge (where a part meets another or opens) stay, and uv seams collapse only
// along themselves (meshoptimizer keeps both sides together), so nothing
// cracks. The same input gives the same triangles with the same meshoptimizer.
SimplifiedPart simplifyPart(const std::vector<std::uint32_t>& triangles, const std::vector<glm::vec3>& pos,
                            float maxError);

// The largest distance from a vertex of `before` to the triangles of `after`
// (infinite when `after` has none). A dropped vertex may be measured against
// another sheet of a thin part (the two faces of a tooth's edge); for a
// surface moved 0.5 mm or less that is the nearer sheet anyway.
float surfaceDeviation(const std::vector<std::uint32_t>& before, const std::vector<std::uint32_t>& after,
                       const std::vector<glm::vec3>& pos);

struct HiddenPartsReport {
  std::string counts;  // "mouth socket 4164 -> 944, ..." (triangles)
  std::size_t before = 0, after = 0;  // triangles in the hidden parts
  float error = 0.0f;                 // metres, the largest of the parts
};
HiddenPartsReport simplifyHiddenParts(TrianglesByMaterial& tri, const std::vector<glm::vec3>& pos,
                                      const HeadMaterials& mat, float maxError = kHiddenPartError);

}  // namespace facegen
