// Frames are antialiased in memory (image/fxaa.hpp) instead of by the GL
// pass: offscreen after the read-back, in the window in its framebuffer. On
// the default head, in three views, both must give the offscreen bytes and
// the GL pass's picture.
#include <gtest/gtest.h>

#include "bundled_head.hpp"
#include "render/offscreen_renderer.hpp"

namespace facsrig::test {
namespace {

struct Difference {
  int pixels = 0, largest = 0;
};
Difference compare(const image::Image& a, const image::Image& b) {
  Difference d;
  for (std::size_t i = 0; i < a.rgba.size(); i += 4) {
    int most = 0;
    for (std::size_t k = 0; k < 4; ++k) most = std::max(most, std::abs(int(a.rgba[i + k]) - int(b.rgba[i + k])));
    d.pixels += most > 0;
    d.largest = std::max(d.largest, most);
  }
  return d;
}

TEST(Fxaa, TheImageFilterGivesWhatTheGlPassGivesOnTheDefaultHead) {
  const model::Model* head = bundledHead();
  if (!head) GTEST_SKIP() << "bundled head not present: " << bundledHeadPath();
  const model::Model& m = *head;
  render::ModelPose pose = render::restPose(m);
  // A smile with the jaw a little open: teeth, lips, creases and the head's outline.
  const auto& names = m.meshes[0].targetNames;
  for (std::size_t t = 0; t < names.size(); ++t)
    if (names[t].rfind("mouthSmile", 0) == 0 || names[t].rfind("cheekSquint", 0) == 0) pose.weights[0][t] = 0.9f;
    else if (names[t] == "jawOpen") pose.weights[0][t] = 0.3f;
  for (auto view : {render::CameraView::Front, render::CameraView::ThreeQuarter, render::CameraView::Profile}) {
    SCOPED_TRACE(int(view));
    constexpr int kW = 320, kH = 288;
    std::unique_ptr<render::OffscreenRenderer> r;
    {
      auto made = render::OffscreenRenderer::create(m, core::RigProfile::permissive(), {kW, kH, view, render::Antialiasing::Fxaa, true});
      ASSERT_TRUE(std::holds_alternative<std::unique_ptr<render::OffscreenRenderer>>(made)) << std::get<std::string>(made);
      r = std::move(std::get<std::unique_ptr<render::OffscreenRenderer>>(made));
    }
    image::Image inMemory, hard;
    ASSERT_TRUE(r->renderPose(pose, inMemory));
    const render::Camera camera = render::frameBounds(m.framingBounds(), view, float(kW) / float(kH));
    // The window's way, filtered in its framebuffer: the same bytes as the
    // offscreen frame (the filter is the same either way up).
    const image::Image inPlace = drawnByRenderer(*r, camera, kW, kH, render::Antialiasing::Fxaa);
    EXPECT_TRUE(inPlace.rgba == inMemory.rgba) << compare(inPlace, inMemory).pixels << " pixels differ";
    r->renderer().setGpuFxaa(true);
    const image::Image onGl = drawnByRenderer(*r, camera, kW, kH, render::Antialiasing::Fxaa);
    r->renderer().setGpuFxaa(false);
    r->setAntialiasing(render::Antialiasing::None);
    ASSERT_TRUE(r->renderPose(pose, hard));
    // The filter did its work: several hundred edge pixels softened...
    EXPECT_GT(compare(hard, onGl).pixels, 400);
    EXPECT_GT(compare(hard, inMemory).pixels, 400);
    // ...and the two agree but for float rounding in a handful of them (1-2
    // of 92,160 here; where an edge's two directions tie, rounding can choose
    // the other and move a pixel a few levels).
    const Difference d = compare(onGl, inMemory);
    EXPECT_LE(d.pixels, kW * kH / 2000);
    EXPECT_LE(d.largest, 8) << d.pixels << " pixels differ";
  }
}

}  // namespace
}  // namespace facsrig::test
