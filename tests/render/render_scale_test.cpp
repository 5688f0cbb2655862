// The live window's --render-scale (Renderer::setRenderScale): a frame is
// drawn at the scaled size with the same camera and scaled up into the
// target with bilinear filtering, so it must match the smaller frame drawn
// on its own and scaled up on the CPU; every antialiasing mode, at rest and
// posed; and a renderer going back to 1 draws what one that never scaled draws.
#include <gtest/gtest.h>

#include <cmath>

#include "bundled_head.hpp"
#include "render/camera.hpp"
#include "render/offscreen_renderer.hpp"

namespace facsrig::test {
namespace {

// GL's linear filter for a blit from sw x sh to w x h: pixel x samples the
// source at (x + 0.5) * sw / w - 0.5, clamped to the edge.
image::Image scaledUp(const image::Image& src, int w, int h) {
  image::Image out;
  out.width = w, out.height = h;
  out.rgba.resize(std::size_t(w) * std::size_t(h) * 4);
  const auto at = [&](int x, int y, int c) {
    x = std::clamp(x, 0, src.width - 1), y = std::clamp(y, 0, src.height - 1);
    return float(src.rgba[(std::size_t(y) * std::size_t(src.width) + std::size_t(x)) * 4 + std::size_t(c)]);
  };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float sx = (float(x) + 0.5f) * float(src.width) / float(w) - 0.5f;
      const float sy = (float(y) + 0.5f) * float(src.height) / float(h) - 0.5f;
      const int x0 = int(std::floor(sx)), y0 = int(std::floor(sy));
      const float fx = sx - float(x0), fy = sy - float(y0);
      for (int c = 0; c < 4; ++c) {
        const float top = at(x0, y0, c) * (1 - fx) + at(x0 + 1, y0, c) * fx;
        const float bottom = at(x0, y0 + 1, c) * (1 - fx) + at(x0 + 1, y0 + 1, c) * fx;
        out.rgba[(std::size_t(y) * std::size_t(w) + std::size_t(x)) * 4 + std::size_t(c)] =
            std::uint8_t(std::lround(top * (1 - fy) + bottom * fy));
      }
    }
  return out;
}

int largestDifference(const image::Image& a, const image::Image& b) {
  int most = 0;
  for (std::size_t i = 0; i < a.rgba.size() && i < b.rgba.size(); ++i) most = std::max(most, std::abs(int(a.rgba[i]) - int(b.rgba[i])));
  return most;
}

TEST(RenderScale, AScaledFrameIsTheSmallerFrameScaledUp) {
  const model::Model* head = bundledHead();
  if (!head) GTEST_SKIP() << "bundled head not present: " << bundledHeadPath();
  struct Case {
    int w, h;
    float scale;
    int sw, sh;
  };
  // 0.75 of 203x121 rounds to 152x91: the aspect moves a little, as in the window.
  for (const Case& c : {Case{192, 128, 0.5f, 96, 64}, Case{203, 121, 0.75f, 152, 91}})
    for (auto aa : {render::Antialiasing::None, render::Antialiasing::Fxaa, render::Antialiasing::Msaa4}) {
      auto scaled = offscreenRenderer(*head, c.w, c.h, render::CameraView::ThreeQuarter, aa);
      auto small = offscreenRenderer(*head, c.sw, c.sh, render::CameraView::ThreeQuarter, aa);
      scaled->renderer().setRenderScale(c.scale);
      const render::Camera camera =
          render::frameBounds(head->framingBounds(), render::CameraView::ThreeQuarter, float(c.w) / float(c.h));
      for (const render::ModelPose& pose : {render::restPose(*head), posedHead(*head, 3)}) {
        SCOPED_TRACE(testing::Message() << c.w << "x" << c.h << " at " << c.scale << ", aa " << int(aa));
        image::Image ignored;
        ASSERT_TRUE(scaled->renderPose(pose, ignored));
        const image::Image shown = drawnByRenderer(*scaled, camera, c.w, c.h, aa);
        scaled->renderer().setRenderScale(1.0f);
        const image::Image full = drawnByRenderer(*scaled, camera, c.w, c.h, aa);
        scaled->renderer().setRenderScale(c.scale);
        // Each renderer's context is current after its renderPose.
        ASSERT_TRUE(small->renderPose(pose, ignored));
        const image::Image drawn = drawnByRenderer(*small, camera, c.sw, c.sh, aa);
        ASSERT_EQ(shown.rgba.size(), std::size_t(c.w) * std::size_t(c.h) * 4);
        // llvmpipe weighs the four texels in 8 bits: within two levels.
        EXPECT_LE(largestDifference(shown, scaledUp(drawn, c.w, c.h)), 2);
        // And not the full-size frame: the smaller one is what was drawn.
        EXPECT_GT(largestDifference(full, shown), 40);
      }
    }
}

TEST(RenderScale, BackAtOneTheFrameIsWhatARendererThatNeverScaledDraws) {
  const model::Model* head = bundledHead();
  if (!head) GTEST_SKIP() << "bundled head not present: " << bundledHeadPath();
  constexpr int kW = 160, kH = 120;
  for (auto aa : {render::Antialiasing::None, render::Antialiasing::Fxaa, render::Antialiasing::Msaa4}) {
    SCOPED_TRACE(int(aa));
    auto once = offscreenRenderer(*head, kW, kH, render::CameraView::Front, aa);
    auto never = offscreenRenderer(*head, kW, kH, render::CameraView::Front, aa);
    const render::Camera camera = render::frameBounds(head->framingBounds(), render::CameraView::Front, float(kW) / kH);
    image::Image ignored;
    ASSERT_TRUE(once->renderPose(posedHead(*head, 3), ignored));
    for (float s : {0.5f, 0.8f, 1.0f}) {
      once->renderer().setRenderScale(s);
      drawnByRenderer(*once, camera, kW, kH, aa);
    }
    const image::Image back = drawnByRenderer(*once, camera, kW, kH, aa);
    ASSERT_TRUE(never->renderPose(posedHead(*head, 3), ignored));
    EXPECT_TRUE(back.rgba == drawnByRenderer(*never, camera, kW, kH, aa).rgba);
    // The offscreen path ignores the scale.
    once->renderer().setRenderScale(0.5f);
    image::Image a, b;
    ASSERT_TRUE(once->renderPose(posedHead(*head, 3), a));
    ASSERT_TRUE(never->renderPose(posedHead(*head, 3), b));
    EXPECT_TRUE(a.rgba == b.rgba);
  }
}

TEST(RenderScale, IsClampedToItsRange) {
  const model::Model* head = bundledHead();
  if (!head) GTEST_SKIP() << "bundled head not present: " << bundledHeadPath();
  auto r = offscreenRenderer(*head, 64, 64, render::CameraView::Front, render::Antialiasing::None);
  render::Renderer& renderer = r->renderer();
  EXPECT_EQ(renderer.renderScale(), 1.0f);
  renderer.setRenderScale(0.5f);
  EXPECT_EQ(renderer.renderScale(), 0.5f);
  renderer.setRenderScale(0.01f);
  EXPECT_EQ(renderer.renderScale(), render::Renderer::kMinRenderScale);
  renderer.setRenderScale(-3.0f);
  EXPECT_EQ(renderer.renderScale(), render::Renderer::kMinRenderScale);
  renderer.setRenderScale(2.0f);
  EXPECT_EQ(renderer.renderScale(), 1.0f);
  renderer.setRenderScale(0.5f);
  renderer.setRenderScale(std::nanf(""));
  EXPECT_EQ(renderer.renderScale(), 1.0f);
}

}  // namespace
}  // namespace facsrig::test
