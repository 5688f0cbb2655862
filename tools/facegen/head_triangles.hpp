// Triangles per material: ICT's parts, with the lips split from the face,
// the tongue from the gums and the cornea from the sclera by geometry.
#pragma once
#include <cstdint>
#include <map>
#include <vector>

#include "bake.hpp"
#include "face_input.hpp"
#include "head_materials.hpp"

namespace facegen {

using TrianglesByMaterial = std::map<int, std::vector<std::uint32_t>>;  // material -> render vertex indices

// `pos` are the render vertices in metres about `pivot` (cm); prints the tongue count.
TrianglesByMaterial assignTriangles(const FaceInput& in, const FaceFrame& fr, const Layout& lay,
                                    const std::vector<glm::vec3>& pos, glm::vec3 pivot, const HeadMaterials& mat);

}  // namespace facegen
