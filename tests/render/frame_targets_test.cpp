// The renderer's own framebuffers (the MSAA target, the FXAA input): at a
// size they cannot be made at, every frame fails with the message naming
// the framebuffer, not a later one, and a good size draws again.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "bundled_head.hpp"
#include "render/renderer.hpp"

namespace facsrig::test {
namespace {

TEST(FrameTargets, AFramebufferThatCannotBeMadeFailsEveryFrameAndTheNextSizeDraws) {
  const model::Model* head = bundledHead();
  if (!head) GTEST_SKIP() << "bundled head not present: " << bundledHeadPath();
  auto r = offscreenRenderer(*head, 64, 64, render::CameraView::Front, render::Antialiasing::Msaa4);
  image::Image scratch;
  ASSERT_TRUE(r->renderPose(render::restPose(*head), scratch));  // the context current
  const render::GlApi& gl = r->glApi();
  GLint renderbuffer = 0, texture = 0;  // the MSAA target is made of the one, the FXAA input of the other
  gl.GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &renderbuffer);
  gl.GetIntegerv(GL_MAX_TEXTURE_SIZE, &texture);
  ASSERT_GT(renderbuffer, 0);
  const int tooLarge = std::max(renderbuffer, texture) + 1;
  const render::Camera cam = render::frameBounds(head->framingBounds(), render::CameraView::Front, 1.0f);
  for (auto [aa, what] : {std::pair{render::Antialiasing::Msaa4, "multisampled framebuffer"},
                          std::pair{render::Antialiasing::Fxaa, "framebuffer"}}) {
    SCOPED_TRACE(what);
    for (int attempt = 0; attempt < 2; ++attempt) {
      SCOPED_TRACE(attempt);
      std::string error;
      EXPECT_FALSE(r->renderer().draw(cam, tooLarge, tooLarge, 0, aa, &error));
      // A target made but not complete must not be kept: the second frame
      // tries again and fails for the same reason, not later on.
      EXPECT_EQ(error, "cannot create a " + std::to_string(tooLarge) + "x" + std::to_string(tooLarge) + " " + what);
      for (int i = 0; i < 16 && gl.GetError() != GL_NO_ERROR; ++i) continue;
    }
  }
  // Back to a size that works (which makes every target afresh): the frame
  // draws as a fresh renderer's does.
  auto fresh = offscreenRenderer(*head, 64, 64, render::CameraView::Front, render::Antialiasing::Msaa4);
  image::Image a, b;
  ASSERT_TRUE(r->renderPose(render::restPose(*head), a));
  ASSERT_TRUE(fresh->renderPose(render::restPose(*head), b));
  EXPECT_TRUE(a.rgba == b.rgba);
}

}  // namespace
}  // namespace facsrig::test
