// Renderer::blendAhead: a sequence whose next pose is blended while the
// current frame is drawn gives the same frames to the byte as one rendered
// a frame at a time, also when the next pose given is not the one that comes.
#include <gtest/gtest.h>

#include "bundled_head.hpp"
#include "render/offscreen_renderer.hpp"

namespace facsrig::test {
namespace {

std::unique_ptr<render::OffscreenRenderer> make(const model::Model& m) {
  return offscreenRenderer(m, 160, 160, render::CameraView::ThreeQuarter, render::Antialiasing::Fxaa);
}

TEST(BlendAhead, GivesTheFramesOfARenderOneFrameAtATime) {
  const model::Model* head = bundledHead();
  if (!head) GTEST_SKIP() << "bundled head not present: " << bundledHeadPath();
  const model::Model& m = *head;
  // Five poses: rest, two expressions, a repeat (nothing to blend), rest again.
  std::vector<render::ModelPose> poses(5, render::restPose(m));
  const std::size_t targets = poses[0].weights[0].size();
  for (std::size_t t = 0; t < targets; ++t) {
    poses[1].weights[0][t] = float(t % 5) * 0.2f;
    poses[2].weights[0][t] = t % 3 == 0 ? 0.8f : 0.0f;
  }
  poses[3] = poses[2];
  auto plain = make(m), ahead = make(m), misled = make(m);
  for (std::size_t f = 0; f < poses.size(); ++f) {
    SCOPED_TRACE(f);
    image::Image a, b, c;
    ASSERT_TRUE(plain->renderPose(poses[f], a));
    const render::ModelPose* next = f + 1 < poses.size() ? &poses[f + 1] : nullptr;
    ASSERT_TRUE(ahead->renderPose(poses[f], b, nullptr, next));
    // Told a pose that does not come next: blended for nothing, then as usual.
    ASSERT_TRUE(misled->renderPose(poses[f], c, nullptr, &poses[(f + 2) % poses.size()]));
    EXPECT_TRUE(a.rgba == b.rgba);
    EXPECT_TRUE(a.rgba == c.rgba);
    if (f == 1) {
      EXPECT_GT(ahead->renderer().stats().aheadMs, 0.0) << "frame 1's blending was done ahead";
    }
  }
}

}  // namespace
}  // namespace facsrig::test
