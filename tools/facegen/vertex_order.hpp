// The order llvmpipe wants: each material's triangles in vertex-cache order,
// the vertices numbered by first use. llvmpipe's vertex splitter shades the
// vertices of each run of 1,023 indices (1,024 rounded down to whole
// triangles) through a 256-entry cache keyed by index modulo 256, so a vertex
// comes back from the cache only while no other vertex of the run shares its
// remainder: the layout's numbering (buildLayout) made it shade the face
// skin's vertices twice each. Only the order changes, not what is drawn;
// identity.bin's map to ICT's vertices follows the new numbering.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "head_mesh.hpp"
#include "head_triangles.hpp"
#include "ict.hpp"

namespace facegen {

// Reorders each material's triangles in `tri` in place (same triangles, same
// winding) and returns new number per old vertex: vertices in order of first
// use (materials in key order), unused ones after them in their old order.
std::vector<std::uint32_t> cacheFriendlyOrder(TrianglesByMaterial& tri, std::size_t vertexCount);

// Renumbers every per-vertex array: old vertex v becomes remap[v].
void renumberVertices(const std::vector<std::uint32_t>& remap, Layout& lay, HeadVertices& hv, TrianglesByMaterial& tri);

// Vertex shader runs llvmpipe's splitter makes for `indices` (runs of 1,023
// indices, a cache of 256 by index modulo 256): what the order is judged by.
std::size_t splitterFetches(const std::vector<std::uint32_t>& indices);

}  // namespace facegen
