// The shading kinds and the node walk the renderer shares with the model:
// the SHADING_* constants the shader gets, material names to kinds, and
// world matrices composed parents first.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>
#include <sstream>

#include "model/model.hpp"
#include "render/shading.hpp"

namespace facsrig::test {
namespace {

using render::Shading;

TEST(Shading, DefinesListEveryKindOnceWithItsValue) {
  const std::string d = render::shadingDefines();
  EXPECT_NE(d.find("#define SHADING_SKIN 0\n"), std::string::npos) << d;
  EXPECT_NE(d.find("#define SHADING_GENERIC 1\n"), std::string::npos) << d;
  EXPECT_NE(d.find("#define SHADING_EYE 2\n"), std::string::npos) << d;
  EXPECT_NE(d.find("#define SHADING_CORNEA 3\n"), std::string::npos) << d;
  EXPECT_NE(d.find("#define SHADING_MOUTH_INTERIOR 4\n"), std::string::npos) << d;
  EXPECT_NE(d.find("#define SHADING_HAIR 5\n"), std::string::npos) << d;
  EXPECT_NE(d.find("#define SHADING_SHADOW_OVERLAY 6\n"), std::string::npos) << d;
  std::istringstream lines(d);
  int n = 0;
  for (std::string line; std::getline(lines, line);) ++n;
  EXPECT_EQ(n, 7);
}

TEST(Shading, MaterialNamesOfTheDefaultHeadAndOthers) {
  struct Case {
    const char* name;
    Shading shading;
    float occlusion;
  };
  const Case cases[] = {
      {"skin", Shading::Skin, 1.0f},           {"lips", Shading::Skin, 1.0f},
      {"skin_head", Shading::Skin, 1.0f},      {"sclera", Shading::Eye, 1.0f},
      {"iris", Shading::Eye, 1.0f},            {"cornea", Shading::Cornea, 1.0f},
      {"lacrimal_fluid", Shading::ShadowOverlay, 1.0f}, {"eye_blend", Shading::ShadowOverlay, 1.0f},
      {"eye_occlusion", Shading::ShadowOverlay, 1.0f},  {"eye_socket", Shading::MouthInterior, 0.6f},
      {"teeth", Shading::MouthInterior, 0.75f}, {"gums", Shading::MouthInterior, 0.45f},
      {"Tongue", Shading::MouthInterior, 0.4f}, {"mouth_cavity", Shading::MouthInterior, 0.4f},
      {"eyelashes", Shading::Hair, 1.0f},      {"Beard_01", Shading::Hair, 1.0f},
      {"metal_button", Shading::Generic, 1.0f},
  };
  for (const Case& c : cases) {
    model::Material m;
    m.name = c.name;
    const render::MaterialShading s = render::shadingOf(&m);
    EXPECT_EQ(int(s.shading), int(c.shading)) << c.name;
    EXPECT_FLOAT_EQ(s.occlusion, c.occlusion) << c.name;
  }
  EXPECT_EQ(int(render::shadingOf(nullptr).shading), int(Shading::Generic));
}

// Root 0 -> child 1 -> grandchild 2; node 3 is outside the scene's roots.
model::Model chain() {
  model::Model m;
  m.nodes.resize(4);
  m.nodes[0].translation = {1, 0, 0};
  m.nodes[0].children = {1};
  m.nodes[1].parent = 0;
  m.nodes[1].scale = {2, 2, 2};
  m.nodes[1].children = {2};
  m.nodes[2].parent = 1;
  m.nodes[2].translation = {0, 1, 0};
  m.nodes[3].translation = {5, 5, 5};
  m.roots = {0};
  return m;
}

TEST(WorldMatrices, RestWalkComposesParentsFirst) {
  const model::Model m = chain();
  const auto w = m.restWorldMatrices();
  ASSERT_EQ(w.size(), 4u);
  const glm::vec3 p = glm::vec3(w[2] * glm::vec4(0, 0, 0, 1));
  EXPECT_FLOAT_EQ(p.x, 1.0f);  // parent's translation
  EXPECT_FLOAT_EQ(p.y, 2.0f);  // own translation scaled by the parent's scale
  EXPECT_EQ(w[3], glm::mat4(1.0f)) << "a node under no root keeps the identity";
}

TEST(WorldMatrices, PosedLocalsReplaceTheRestOnesAndTheOutputIsResized) {
  const model::Model m = chain();
  std::vector<glm::mat4> w(9, glm::mat4(0.0f));
  m.worldMatrices([](std::size_t n) { return glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, float(n + 1))); }, w);
  ASSERT_EQ(w.size(), 4u);
  EXPECT_FLOAT_EQ(glm::vec3(w[2] * glm::vec4(0, 0, 0, 1)).z, 6.0f);  // 1 + 2 + 3
  EXPECT_EQ(w[3], glm::mat4(1.0f));
}

}  // namespace
}  // namespace facsrig::test
