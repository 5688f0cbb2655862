// The skin's scene is flushed to llvmpipe's rasterisers before the rest of
// the frame is drawn (Renderer::setSkinFlush): once a frame when parts follow
// the skin, never when nothing does; and the frame is the same to the byte
// as one drawn as a single scene, offscreen and through Renderer::draw, in
// every view and antialiasing mode, at rest and posed.
#include <gtest/gtest.h>

#include "bundled_head.hpp"
#include "render/camera.hpp"
#include "render/offscreen_renderer.hpp"

namespace facsrig::test {
namespace {

TEST(SkinFlush, OnceAFrameAndTheFrameIsTheSameAsOneScene) {
  const model::Model* head = bundledHead();
  if (!head) GTEST_SKIP() << "bundled head not present: " << bundledHeadPath();
  const render::ModelPose posed = posedHead(*head, 3);
  constexpr int kSize = 160;
  for (auto aa : {render::Antialiasing::None, render::Antialiasing::Fxaa, render::Antialiasing::Msaa4}) {
    auto flushed = offscreenRenderer(*head, kSize, kSize, render::CameraView::Front, aa);
    auto whole = offscreenRenderer(*head, kSize, kSize, render::CameraView::Front, aa);
    whole->renderer().setSkinFlush(false);  // flushed: the default
    for (auto view : {render::CameraView::Front, render::CameraView::ThreeQuarter, render::CameraView::Profile}) {
      flushed->setCamera(view);
      whole->setCamera(view);
      for (const render::ModelPose& pose : {render::restPose(*head), posed}) {
        SCOPED_TRACE(testing::Message() << "view " << int(view) << " aa " << int(aa));
        image::Image a, b;
        ASSERT_TRUE(flushed->renderPose(pose, a));
        EXPECT_EQ(flushed->renderer().stats().skinFlushes, 1);
        ASSERT_TRUE(whole->renderPose(pose, b));
        EXPECT_EQ(whole->renderer().stats().skinFlushes, 0);
        EXPECT_TRUE(a.rgba == b.rgba);
        // The live window's path: into a framebuffer of the caller's.
        const render::Camera camera = render::frameBounds(head->framingBounds(), view, 1.0f);
        ASSERT_TRUE(flushed->renderPose(pose, a));
        const image::Image fa = drawnByRenderer(*flushed, camera, kSize, kSize, aa);
        EXPECT_EQ(flushed->renderer().stats().skinFlushes, 2);  // renderPose's frame and draw's
        ASSERT_TRUE(whole->renderPose(pose, b));
        const image::Image fb = drawnByRenderer(*whole, camera, kSize, kSize, aa);
        EXPECT_TRUE(fa.rgba == fb.rgba);
        EXPECT_GT(fa.rgba.size(), 0u);
      }
    }
  }
}

TEST(SkinFlush, NoneWhenNothingFollowsTheSkin) {
  const model::Model* head = bundledHead();
  if (!head) GTEST_SKIP() << "bundled head not present: " << bundledHeadPath();
  model::Model m = *head;  // every part opaque skin: one pass, nothing to bin after it
  for (auto& material : m.materials) {
    material.name = "skin";
    material.alphaMode = model::AlphaMode::Opaque;
  }
  for (auto& mesh : m.meshes)
    for (auto& primitive : mesh.primitives) primitive.material = 0;
  auto r = offscreenRenderer(m, 96, 96, render::CameraView::Front, render::Antialiasing::Fxaa);
  image::Image out;
  ASSERT_TRUE(r->renderPose(render::restPose(m), out));
  EXPECT_EQ(r->renderer().stats().skinFlushes, 0);
}

}  // namespace
}  // namespace facsrig::test
