// `bench --stages` waits for the GPU between stages: that must not change a
// single pixel, in any antialiasing mode, static or morphing, and every
// stage the default head has must get time.
#include <gtest/gtest.h>

#include <cstdlib>

#include "model/gltf_loader.hpp"
#include "render/offscreen_renderer.hpp"
#include "render/stage_timer.hpp"

namespace facsrig::test {
using namespace facsrig::core;
using namespace facsrig::image;
namespace {

using render::Stage;

std::unique_ptr<render::OffscreenRenderer> defaultHead(render::Antialiasing aa) {
  const char* env = std::getenv("FACSRIG_ASSETS");
  const std::string dir = env && *env ? env : FACSRIG_SOURCE_ASSETS;
  auto m = model::loadModel(dir + "/face/face.glb");
  if (auto* e = std::get_if<std::string>(&m)) throw std::runtime_error(*e);
  render::OffscreenOptions o;
  o.width = 320;
  o.height = 240;
  o.antialiasing = aa;
  o.allowMissing = true;
  auto r = render::OffscreenRenderer::create(std::get<model::Model>(std::move(m)), RigProfile::permissive(), o);
  if (auto* e = std::get_if<std::string>(&r)) throw std::runtime_error(*e);
  return std::move(std::get<std::unique_ptr<render::OffscreenRenderer>>(r));
}

// Every target at a different weight, as the bench's morph run does.
render::ModelPose morphing(const model::Model& m, int frame) {
  render::ModelPose pose = render::restPose(m);
  for (auto& mesh : pose.weights)
    for (std::size_t t = 0; t < mesh.size(); ++t) mesh[t] = float((t * 7 + std::size_t(frame) * 3) % 10) / 10.0f;
  return pose;
}

class StageTimerTest : public ::testing::TestWithParam<render::Antialiasing> {};

TEST_P(StageTimerTest, ProfilingLeavesPixelsAlone) {
  auto r = defaultHead(GetParam());
  render::StageTimer timer(&r->glApi());
  for (int frame = 0; frame < 3; ++frame) {
    const render::ModelPose pose = frame == 0 ? render::restPose(r->model()) : morphing(r->model(), frame);
    Image plain, profiled;
    r->renderer().setStageTimer(nullptr);
    ASSERT_TRUE(r->renderPose(render::restPose(r->model()), plain));  // a different pose in between
    ASSERT_TRUE(r->renderPose(pose, plain));
    r->renderer().setStageTimer(&timer);
    ASSERT_TRUE(r->renderPose(render::restPose(r->model()), profiled));
    ASSERT_TRUE(r->renderPose(pose, profiled));
    timer.endFrame();
    r->renderer().setStageTimer(nullptr);
    ASSERT_EQ(plain.rgba.size(), profiled.rgba.size());
    EXPECT_TRUE(plain.rgba == profiled.rgba) << "frame " << frame;
  }
  EXPECT_EQ(timer.frames(), 3);
  for (Stage s : {Stage::Skin, Stage::Eyes, Stage::Mouth, Stage::Layers, Stage::Backdrop, Stage::Readback})
    EXPECT_GT(timer.meanMs(s), 0.0) << render::stageName(s);
  if (GetParam() != render::Antialiasing::None) {
    EXPECT_GT(timer.meanMs(Stage::Antialias), 0.0);
  }
  EXPECT_EQ(timer.meanMs(Stage::Encode), 0.0);  // only the bench encodes
}

INSTANTIATE_TEST_SUITE_P(Modes, StageTimerTest,
                         ::testing::Values(render::Antialiasing::None, render::Antialiasing::Fxaa,
                                           render::Antialiasing::Msaa4));

TEST(StageTimer, OffMeansNoTime) {
  render::StageTimer off;
  off.start();
  off.mark(Stage::Skin);
  off.add(Stage::Blend, 3.0);
  off.endFrame();
  EXPECT_FALSE(off.enabled());
  EXPECT_EQ(off.meanMs(Stage::Blend), 0.0);
  EXPECT_EQ(off.meanMs(Stage::Skin), 0.0);
}

}  // namespace
}  // namespace facsrig::test
