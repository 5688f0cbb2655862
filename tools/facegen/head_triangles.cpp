#include "head_triangles.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace facegen {

namespace {

// The centre of triangle k (indices t[k..k+2]) back in ICT's centimetres.
glm::vec3 centreCm(const std::vector<glm::vec3>& pos, const std::vector<std::uint32_t>& t, std::size_t k, glm::vec3 pivot) {
  return (pos[t[k]] + pos[t[k + 1]] + pos[t[k + 2]]) / (3.0f * kToMetres) + pivot;
}

void addTriangle(TrianglesByMaterial& tri, int mat, const std::vector<std::uint32_t>& t, std::size_t k) {
  tri[mat].insert(tri[mat].end(), t.begin() + std::ptrdiff_t(k), t.begin() + std::ptrdiff_t(k) + 3);
}

// Lips split from the face by ICT's outer lip contour (landmarks 48-59).
void splitLips(const FaceFrame& fr, const Layout& lay, const std::vector<glm::vec3>& pos, glm::vec3 pivot,
               const HeadMaterials& mat, TrianglesByMaterial& tri) {
  glm::vec2 lip[12];
  float lipZ = 1e9f;
  for (int i = 0; i < 12; ++i) lip[i] = glm::vec2(fr.lm[48 + std::size_t(i)]), lipZ = std::min(lipZ, fr.lm[48 + std::size_t(i)].z);
  const auto& t = lay.triangles[kFace];
  for (std::size_t k = 0; k < t.size(); k += 3) {
    const glm::vec3 c = centreCm(pos, t, k, pivot);
    bool inside = false;
    for (int a = 0, b = 11; a < 12; b = a++)
      if ((lip[a].y > c.y) != (lip[b].y > c.y) &&
          c.x < (lip[b].x - lip[a].x) * (c.y - lip[a].y) / (lip[b].y - lip[a].y) + lip[a].x)
        inside = !inside;
    addTriangle(tri, inside && c.z > lipZ - 1.0f ? mat.lips : mat.skin, t, k);
  }
}

// Gums and tongue are one connected mesh: the tongue is what lies inside
// the lower dental arch (behind the incisors, between the molars, below
// the top of the lower teeth).
void splitTongue(const FaceInput& in, const Layout& lay, const std::vector<glm::vec3>& pos, glm::vec3 pivot,
                 const HeadMaterials& mat, TrianglesByMaterial& tri) {
  const std::vector<glm::vec3>& v = in.mesh.v;
  float teethY = 0.0f, lowTop = -1e9f, incisorZ = -1e9f, halfWidth = 0.0f;
  const auto teeth = partVertices(in, kTeeth);
  for (std::size_t i : teeth) teethY += v[i].y;
  teethY /= float(teeth.size());
  for (std::size_t i : teeth)
    if (v[i].y < teethY) {
      lowTop = std::max(lowTop, v[i].y);
      incisorZ = std::max(incisorZ, v[i].z);
      halfWidth = std::max(halfWidth, std::abs(v[i].x));
    }
  const auto& t = lay.triangles[kGumsTongue];
  std::size_t tongueTris = 0;
  for (std::size_t k = 0; k < t.size(); k += 3) {
    const glm::vec3 c = centreCm(pos, t, k, pivot);
    const bool tongue = std::abs(c.x) < halfWidth - 0.45f && c.z < incisorZ - 0.45f && c.y < lowTop + 0.2f &&
                        c.y > lowTop - 2.5f;
    tongueTris += tongue;
    addTriangle(tri, tongue ? mat.tongue : mat.gums, t, k);
  }
  std::printf("facegen: gums and tongue: %zu of %zu triangles are tongue\n", tongueTris, t.size() / 3);
}

// ICT's sclera is the eye's outer shell, bulging over the iris: its front
// cap (over the iris and a little beyond) is the clear cornea.
void splitCornea(const FaceFrame& fr, const Layout& lay, const std::vector<glm::vec3>& pos, glm::vec3 pivot,
                 const HeadMaterials& mat, TrianglesByMaterial& tri) {
  for (Part sp : {kScleraL, kScleraR}) {
    const auto& t = lay.triangles[sp];
    const int e = sp == kScleraL ? 0 : 1;
    const float limbus = std::asin(std::clamp(fr.irisRadius[e] / fr.eyeRadius[e], 0.0f, 1.0f));
    for (std::size_t k = 0; k < t.size(); k += 3) {
      const glm::vec3 c = centreCm(pos, t, k, pivot);
      const float th = std::acos(std::clamp(glm::dot(glm::normalize(c - fr.eyeCentre[e]), fr.eyeAxis[e]), -1.0f, 1.0f));
      addTriangle(tri, th < limbus * 1.08f ? mat.cornea : mat.sclera, t, k);
    }
  }
}

}  // namespace

TrianglesByMaterial assignTriangles(const FaceInput& in, const FaceFrame& fr, const Layout& lay,
                                    const std::vector<glm::vec3>& pos, glm::vec3 pivot, const HeadMaterials& mat) {
  TrianglesByMaterial tri;
  auto whole = [&](int m, Part p) { tri[m].insert(tri[m].end(), lay.triangles[p].begin(), lay.triangles[p].end()); };
  splitLips(fr, lay, pos, pivot, mat, tri);
  whole(mat.head, kHeadNeck);
  whole(mat.cavity, kMouthSocket);
  whole(mat.socket, kEyeSocketL);
  whole(mat.socket, kEyeSocketR);
  splitTongue(in, lay, pos, pivot, mat, tri);
  whole(mat.teeth, kTeeth);
  splitCornea(fr, lay, pos, pivot, mat, tri);
  whole(mat.iris, kIrisL);
  whole(mat.irisR, kIrisR);
  whole(mat.lacrimal, kLacrimalL);
  whole(mat.lacrimal, kLacrimalR);
  whole(mat.blend, kEyeBlendL);
  whole(mat.blend, kEyeBlendR);
  whole(mat.occlusion, kOcclusionL);
  whole(mat.occlusion, kOcclusionR);
  whole(mat.lash, kLashesL);
  whole(mat.lash, kLashesR);
  return tri;
}

}  // namespace facegen
