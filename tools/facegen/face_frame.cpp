#include "face_frame.hpp"

#include <algorithm>

namespace facegen {

namespace {

// Eye `e` (0 left, 1 right): the sclera's centre and mean radius, the gaze
// through the middle of the iris's front and the iris's radius about it.
void measureEye(const FaceInput& in, int e, FaceFrame& fr) {
  const std::vector<glm::vec3>& v = in.mesh.v;
  const auto sclera = partVertices(in, e == 0 ? kScleraL : kScleraR);
  const auto iris = partVertices(in, e == 0 ? kIrisL : kIrisR);
  if (sclera.empty() || iris.empty())
    throw InputError(std::string(e == 0 ? "left" : "right") + " eye: no sclera or iris faces");
  glm::vec3 lo(1e9f), hi(-1e9f);
  for (std::size_t i : sclera) lo = glm::min(lo, v[i]), hi = glm::max(hi, v[i]);
  glm::vec3 c = (lo + hi) * 0.5f;
  float r = 0.0f;
  for (std::size_t i : sclera) r += glm::length(v[i] - c);
  r /= float(sclera.size());
  // The iris's front is a flat disk turned a few degrees outward: its most
  // forward vertex lies on the rim, so the gaze goes through the middle of
  // the vertices within 2 mm of it (that one vertex put the painted pupil
  // 3 mm off the disk's centre, beside the dark hole of ICT's mesh).
  float frontZ = -1e9f;
  for (std::size_t i : iris) frontZ = std::max(frontZ, v[i].z);
  glm::vec3 front(0.0f);
  int n = 0;  // at least the most forward vertex itself
  for (std::size_t i : iris)
    if (v[i].z > frontZ - 0.2f) front += v[i], ++n;
  const glm::vec3 axis = glm::normalize(front / float(n) - c);
  float ir = 0.0f;
  for (std::size_t i : iris) {
    const glm::vec3 q = v[i] - c;
    if (glm::dot(q, axis) > 0.5f * r) ir = std::max(ir, glm::length(q - glm::dot(q, axis) * axis));
  }
  fr.eyeCentre[e] = c;
  fr.eyeAxis[e] = axis;
  fr.eyeRadius[e] = r;
  // ICT's iris mesh reaches well past the limbus; paint the iris at a human
  // proportion (11.7 mm of a 24 mm eyeball ~ 0.4 of its radius).
  fr.irisRadius[e] = std::min(ir, 0.4f * r);
}

}  // namespace

FaceFrame measureFaceFrame(const FaceInput& in) {
  FaceFrame fr;
  for (int i = 0; i < 68; ++i) fr.lm[std::size_t(i)] = in.mesh.v[std::size_t(kLandmarks[std::size_t(i)])];
  for (int e = 0; e < 2; ++e) measureEye(in, e, fr);
  return fr;
}

glm::vec3 neckPivot(const FaceFrame& fr) {
  const glm::vec3 ear = (fr.lm[0] + fr.lm[16]) * 0.5f;
  return glm::vec3(0.0f, ear.y - 2.5f, ear.z - 1.0f);
}

}  // namespace facegen
