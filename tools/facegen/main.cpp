// facegen: builds assets/face/ (face.glb, profile.json, identity.bin, NOTICE)
// from an extracted ICT-FaceKit FaceXModel/ folder.
// Usage: facegen <FaceXModel dir> <output dir>
// Stages: read the inputs, measure the face frame, add the generated targets,
// lay out the render vertices, bake textures, add materials, assign triangles
// (fewer for the hidden parts), order triangles and vertices for llvmpipe,
// build the mesh, its wrinkle map and the nodes, then write face.glb, identity.bin and profile.json.
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <utility>

#include "face_frame.hpp"
#include "face_input.hpp"
#include "generated_shapes.hpp"
#include "head_materials.hpp"
#include "head_mesh.hpp"
#include "head_triangles.hpp"
#include "hidden_parts.hpp"
#include "identity_file.hpp"
#include "profile.hpp"
#include "vertex_order.hpp"
#include "wrinkle_map.hpp"

using namespace facegen;

namespace {

void writeFile(const std::string& path, const void* data, std::size_t n) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error(path + ": cannot write");
  out.write(static_cast<const char*>(data), std::streamsize(n));
  if (!out) throw std::runtime_error(path + ": write failed");
}

// Counts the vertex shader runs of llvmpipe's splitter over every material's triangles.
std::size_t shaderRuns(const TrianglesByMaterial& tri) {
  std::size_t n = 0;
  for (const auto& [mat, t] : tri) n += splitterFetches(t);
  return n;
}

// face.glb: textures, materials, the mesh with its targets, nodes and scene.
// `lay` comes back renumbered in the glb's vertex order (identity.bin follows it).
std::vector<std::uint8_t> buildGlb(const FaceInput& in, const FaceFrame& fr, const std::vector<Shape>& shapes,
                                   Layout& lay, glm::vec3 pivot) {
  HeadVertices hv = headVertices(in.mesh, lay, pivot);
  GlbBuilder g;
  const HeadTextures tex = bakeHeadTextures(g, in, fr, hv.objNormals);
  const HeadMaterials mat = addHeadMaterials(g, tex);
  TrianglesByMaterial tri = assignTriangles(in, fr, lay, hv.position, pivot, mat);
  const HiddenPartsReport hidden = simplifyHiddenParts(tri, hv.position, mat);
  std::printf("facegen: hidden parts %zu -> %zu triangles (%s; surface within %.3f mm)\n", hidden.before,
              hidden.after, hidden.counts.c_str(), hidden.error * 1e3f);
  const std::size_t fetchesBefore = shaderRuns(tri);
  renumberVertices(cacheFriendlyOrder(tri, lay.topo.size()), lay, hv, tri);
  std::printf("facegen: vertex order for llvmpipe's splitter: %zu -> %zu vertex shader runs a frame\n", fetchesBefore,
              shaderRuns(tri));
  const HeadMeshReport r = addHeadMesh(g, in.mesh, lay, hv, shapes, tri);
  const std::size_t wrinkleBytes = addWrinkleMap(g, in, fr, lay, hv.objNormals);
  addHeadNodes(g, in.mesh, fr, pivot);
  std::vector<std::uint8_t> glb = g.finish();
  std::printf("facegen: %zu vertices (%zu ICT vertices, split at uv seams), %zu triangles, %zu primitives, "
              "%zu morph targets (%zu sparse entries, threshold %.3f mm, largest dropped delta %.4f mm), "
              "textures %zu bytes (wrinkle map %zu), face.glb %zu bytes\n",
              lay.topo.size(), in.mesh.v.size(), r.triangles, r.primitives, shapes.size(), r.sparseEntries,
              kSparseThreshold * 10.0f, r.maxDropped * 10.0f, tex.bytes + wrinkleBytes, wrinkleBytes, glb.size());
  return glb;
}

void generate(const std::string& dir, const std::string& outDir) {
  FaceInput in = readFaceInput(dir);
  const FaceFrame fr = measureFaceFrame(in);
  const glm::vec3 pivot = neckPivot(fr);
  std::vector<Shape> shapes = std::move(in.shapes);  // ICT's, then the generated ones
  addGeneratedShapes(in, fr, pivot, shapes);
  reportBlinkSide(shapes, in.mesh.v);

  Layout lay = buildLayout(in.mesh, in.parts);
  const std::vector<std::uint8_t> glb = buildGlb(in, fr, shapes, lay, pivot);
  writeFile(outDir + "/face.glb", glb.data(), glb.size());

  IdentityReport ir;
  const std::vector<std::uint8_t> id = identityFile(in.mesh.v.size(), lay.topo, in.identity, ir);
  writeFile(outDir + "/identity.bin", id.data(), id.size());

  const std::string prof = makeProfile().dump(2) + "\n";
  writeFile(outDir + "/profile.json", prof.data(), prof.size());
  std::printf("facegen: identity.bin %zu bytes: %d modes (%d int16, %d int8), largest quantisation error %.4f mm\n",
              id.size(), kIdentityModes, ir.wideModes, kIdentityModes - ir.wideModes, ir.worstError * 1000.0f);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s <FaceXModel dir> <output dir>\n", argv[0]);
    return 2;
  }
  try {
    generate(argv[1], argv[2]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "facegen: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
