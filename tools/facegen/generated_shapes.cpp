#include "generated_shapes.hpp"

#include <algorithm>
#include <cstdio>
#include <glm/gtc/quaternion.hpp>

#include "targets.hpp"

namespace facegen {

namespace {

// Head pose: node "head" (at the pivot) turns rigidly; neck* targets turn the neck back.
void addNeckShapes(const std::vector<glm::vec3>& v, const FaceFrame& fr, glm::vec3 pivot, std::vector<Shape>& shapes) {
  float yMin = 1e9f;
  for (const glm::vec3& p : v) yMin = std::min(yMin, p.y);
  const float yLow = yMin + 1.5f, yHigh = fr.lm[8].y - 0.5f;
  struct Pose { const char* name; glm::vec3 axis; float deg; glm::vec3 offset; };
  const Pose poses[] = {{"neckTurnLeft", {0, 1, 0}, 30, {}}, {"neckTurnRight", {0, 1, 0}, -30, {}},
                        {"neckUp", {1, 0, 0}, -20, {}},      {"neckDown", {1, 0, 0}, 20, {}},
                        {"neckTiltLeft", {0, 0, -1}, 20, {}}, {"neckTiltRight", {0, 0, 1}, 20, {}},
                        {"neckForward", {}, 0, {0, 0, 2}},    {"neckBack", {}, 0, {0, 0, -2}}};
  for (const Pose& q : poses)
    shapes.push_back({q.name, q.deg != 0 ? neckCounterRotation(v, pivot, q.axis, q.deg, yLow, yHigh)
                                         : neckCounterTranslation(v, q.offset, yLow, yHigh)});
}

// Eye rotation: ICT's eyeLook shapes move the lids but not the eyeballs, so the
// eyeballs (sclera, cornea, iris) turn about their centres in targets of their own.
void addEyeTurnShapes(const FaceInput& in, const FaceFrame& fr, std::vector<Shape>& shapes) {
  const std::vector<glm::vec3>& v = in.mesh.v;
  std::vector<int> eyeOf(v.size(), -1);
  for (Part p : {kScleraL, kIrisL})
    for (std::size_t i : partVertices(in, p)) eyeOf[i] = 0;
  for (Part p : {kScleraR, kIrisR})
    for (std::size_t i : partVertices(in, p)) eyeOf[i] = 1;
  struct Turn { const char* name; glm::vec3 axis; float deg; };
  for (const Turn& t : {Turn{"eyesTurnLeft", {0, 1, 0}, 25}, Turn{"eyesTurnRight", {0, 1, 0}, -25},
                        Turn{"eyesUp", {1, 0, 0}, -20}, Turn{"eyesDown", {1, 0, 0}, 20}}) {
    std::vector<glm::vec3> d(v.size(), glm::vec3(0.0f));
    const glm::quat q = glm::angleAxis(glm::radians(t.deg), t.axis);
    for (std::size_t i = 0; i < v.size(); ++i)
      if (eyeOf[i] >= 0) {
        const glm::vec3 c = fr.eyeCentre[eyeOf[i]];
        d[i] = c + q * (v[i] - c) - v[i];
      }
    shapes.push_back({t.name, d});
  }
}

void addNostrilShapes(const FaceInput& in, const FaceFrame& fr, std::vector<Shape>& shapes) {
  const std::vector<glm::vec3>& v = in.mesh.v;
  std::vector<bool> skin(v.size(), false);
  for (std::size_t i : partVertices(in, kFace)) skin[i] = true;
  // Landmarks 31 and 35 are the nostril wings' lower ends; the wing sits a little above and out.
  const glm::vec3 alaA = fr.lm[31] + glm::vec3(fr.lm[31].x > 0 ? 0.25f : -0.25f, 0.25f, -0.2f);
  const glm::vec3 alaB = fr.lm[35] + glm::vec3(fr.lm[35].x > 0 ? 0.25f : -0.25f, 0.25f, -0.2f);
  const glm::vec3 alaL = alaA.x > 0 ? alaA : alaB, alaR = alaA.x > 0 ? alaB : alaA;
  shapes.push_back({"nostrilDilate_L", nostrilWing(v, skin, alaL, 0.45f, 0.15f, 1.2f)});
  shapes.push_back({"nostrilDilate_R", nostrilWing(v, skin, alaR, 0.45f, 0.15f, 1.2f)});
  std::vector<glm::vec3> both = nostrilWing(v, skin, alaL, 0.45f, -0.1f, 1.2f);
  const std::vector<glm::vec3> r = nostrilWing(v, skin, alaR, 0.45f, -0.1f, 1.2f);
  for (std::size_t i = 0; i < both.size(); ++i) both[i] += r[i];
  shapes.push_back({"nostrilCompress", both});
}

}  // namespace

void addGeneratedShapes(const FaceInput& in, const FaceFrame& fr, glm::vec3 pivot, std::vector<Shape>& shapes) {
  addNeckShapes(in.mesh.v, fr, pivot, shapes);
  addEyeTurnShapes(in, fr, shapes);
  addNostrilShapes(in, fr, shapes);
}

void reportBlinkSide(const std::vector<Shape>& shapes, const std::vector<glm::vec3>& neutral) {
  for (const Shape& s : shapes)
    if (s.name == "eyeBlink_L") {
      double sx = 0, n = 0;
      for (std::size_t i = 0; i < s.d.size(); ++i)
        if (glm::length(s.d[i]) > 0.05f) sx += neutral[i].x, ++n;
      std::printf("facegen: eyeBlink_L moves vertices at mean x = %.2f cm\n", n > 0 ? sx / n : 0.0);
    }
}

}  // namespace facegen
