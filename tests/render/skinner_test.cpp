// CPU skinning (render/skinner, model::jointMatrices) on a hand-made stream:
// where skinned vertices, normals and tangents go, worked out by hand.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "render/skinner.hpp"

using namespace facsrig;

namespace {

void expectNear(glm::vec3 a, glm::vec3 b, const char* what) {
  EXPECT_NEAR(glm::length(a - b), 0.0f, 1e-5f) << what << ": (" << a.x << ", " << a.y << ", " << a.z << ")";
}

// Joint 0 stays at the origin; joint 1 was bound at y = 1 and is now turned
// 90 degrees about x there: a vertex on it at (0, 2, 0) swings to (0, 1, 1).
struct Rig {
  model::VertexStream stream;
  model::Skin skin;
  std::vector<glm::mat4> world;
  Rig() {
    stream.positions = {{0, 2, 0}, {0, 2, 0}, {1, 0, 0}};
    stream.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    stream.tangents = {{0, 1, 0, -1}, {0, 1, 0, -1}, {0, 1, 0, -1}};
    stream.joints = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 0, 0}};
    stream.weights = {{1, 0, 0, 0}, {0.5f, 0.5f, 0, 0}, {1, 0, 0, 0}};
    skin.joints = {0, 1};
    skin.inverseBind = {glm::mat4(1.0f), glm::inverse(glm::translate(glm::mat4(1.0f), glm::vec3(0, 1, 0)))};
    world = {glm::mat4(1.0f), glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(0, 1, 0)), glm::radians(90.0f),
                                          glm::vec3(1, 0, 0))};
  }
};

}  // namespace

TEST(Skinner, VerticesFollowTheirJointsByWorldTimesInverseBind) {
  Rig r;
  const std::vector<glm::mat4> joints = model::jointMatrices(r.skin, r.world);
  std::vector<glm::mat3> normals;
  for (const glm::mat4& m : joints) normals.push_back(glm::inverseTranspose(glm::mat3(m)));
  render::Skinner s(r.stream);
  s.skin(r.stream.positions, r.stream.normals, joints, normals);
  // On joint 1: turned about its bind point (inverse bind first, then the joint's world).
  expectNear(s.positions()[0], {0, 1, 1}, "position on joint 1");
  expectNear(s.normals()[0], {0, -1, 0}, "normal on joint 1");
  expectNear(glm::vec3(s.tangents()[0]), {0, 0, 1}, "tangent on joint 1");
  EXPECT_EQ(s.tangents()[0].w, -1.0f);  // handedness kept
  // Half and half: the blend of the two matrices.
  expectNear(s.positions()[1], (glm::vec3(0, 2, 0) + glm::vec3(0, 1, 1)) * 0.5f, "position on both");
  expectNear(s.normals()[1], glm::normalize(glm::vec3(0, -0.5f, 0.5f)), "normal on both");
  // On joint 0, which did not move.
  expectNear(s.positions()[2], {1, 0, 0}, "position on joint 0");
  expectNear(s.normals()[2], {0, 0, 1}, "normal on joint 0");
}

TEST(Skinner, SkinsTheBlendedVerticesNotTheRest) {
  Rig r;
  const std::vector<glm::mat4> joints = model::jointMatrices(r.skin, r.world);
  const std::vector<glm::mat3> normals(2, glm::mat3(1.0f));
  render::Skinner s(r.stream);
  // A morph moved vertex 0 up by 1 before skinning: on joint 1 that is +z after the turn.
  std::vector<glm::vec3> blended = r.stream.positions;
  blended[0] += glm::vec3(0, 1, 0);
  s.skin(blended, r.stream.normals, joints, normals);
  expectNear(s.positions()[0], {0, 1, 2}, "morphed then skinned");
}

TEST(Skinner, JointsWithoutWeightAreNeverRead) {
  Rig r;
  r.stream.joints[2] = {0, 9, 9, 9};  // out of the skin, but weighted 0
  const std::vector<glm::mat4> joints = model::jointMatrices(r.skin, r.world);
  const std::vector<glm::mat3> normals(2, glm::mat3(1.0f));
  render::Skinner s(r.stream);
  s.skin(r.stream.positions, r.stream.normals, joints, normals);
  expectNear(s.positions()[2], {1, 0, 0}, "weightless joints ignored");
}
