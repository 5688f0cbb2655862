// MSAA frames get the backdrop's samples and are resolved only in the
// rectangle that holds the character, with the once-resolved backdrop
// copied around it (Renderer::setMsaaCharacterRect). The frame must be the same to the byte
// as one resolved whole: offscreen and through Renderer::draw, in every
// view, at rest and posed, at odd sizes, with the character cut by the
// frame's edge, beside the panel, small in the frame and out of view.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "bundled_head.hpp"
#include "render/camera.hpp"
#include "render/camera_orbit.hpp"
#include "render/offscreen_renderer.hpp"

namespace facsrig::test {
namespace {

TEST(MsaaRect, OffscreenFramesAreTheSameAsOnesResolvedWhole) {
  const model::Model* head = bundledHead();
  if (!head) GTEST_SKIP() << "bundled head not present: " << bundledHeadPath();
  const render::ModelPose posed = posedHead(*head, 7);
  for (const auto& [w, h] : {std::pair{160, 160}, std::pair{203, 121}}) {
    auto rect = offscreenRenderer(*head, w, h, render::CameraView::Front, render::Antialiasing::Msaa4);
    auto whole = offscreenRenderer(*head, w, h, render::CameraView::Front, render::Antialiasing::Msaa4);
    whole->renderer().setMsaaCharacterRect(false);  // the rectangle: the default
    for (auto view : {render::CameraView::Front, render::CameraView::ThreeQuarter, render::CameraView::Profile}) {
      rect->setCamera(view);
      whole->setCamera(view);
      for (const render::ModelPose& pose : {render::restPose(*head), posed}) {
        SCOPED_TRACE(testing::Message() << w << "x" << h << " view " << int(view));
        image::Image a, b;
        ASSERT_TRUE(rect->renderPose(pose, a));
        ASSERT_TRUE(whole->renderPose(pose, b));
        ASSERT_EQ(a.rgba.size(), std::size_t(w) * std::size_t(h) * 4);
        EXPECT_TRUE(a.rgba == b.rgba);
      }
    }
  }
}

TEST(MsaaRect, ThroughTheWindowsPathCutByTheFrameBesideThePanelOrOutOfView) {
  const model::Model* head = bundledHead();
  if (!head) GTEST_SKIP() << "bundled head not present: " << bundledHeadPath();
  constexpr int kW = 180, kH = 120;
  auto rect = offscreenRenderer(*head, kW, kH, render::CameraView::Front, render::Antialiasing::Msaa4);
  auto whole = offscreenRenderer(*head, kW, kH, render::CameraView::Front, render::Antialiasing::Msaa4);
  whole->renderer().setMsaaCharacterRect(false);
  const model::Bounds box = head->framingBounds();
  const render::Camera framed = render::frameBounds(box, render::CameraView::ThreeQuarter, float(kW) / float(kH));
  render::Camera away = framed;  // 40 degrees aside: the head in front of the camera, out of the view
  away.view = glm::lookAt(framed.position, framed.position + 0.766f * framed.forward + 0.643f * framed.right, framed.up);
  const std::pair<const char*, render::Camera> cameras[] = {
      {"framed", framed},
      {"zoomed in, cut by the frame", render::orbitCamera(framed, box.center(), 20.0f, 10.0f, 3.0f)},
      {"zoomed out, small", render::orbitCamera(framed, box.center(), -40.0f, 0.0f, 0.5f)},
      {"beside the panel", render::placeInRegion(render::orbitCamera(framed, box.center(), 30.0f, 0.0f, 1.5f), 70, 110, kW)},
      {"out of view", away},
  };
  for (const render::ModelPose& pose : {render::restPose(*head), posedHead(*head, 7)})
    for (const auto& [name, camera] : cameras) {
      SCOPED_TRACE(name);
      image::Image ignored;
      ASSERT_TRUE(rect->renderPose(pose, ignored));
      const image::Image a = drawnByRenderer(*rect, camera, kW, kH, render::Antialiasing::Msaa4);
      ASSERT_TRUE(whole->renderPose(pose, ignored));
      const image::Image b = drawnByRenderer(*whole, camera, kW, kH, render::Antialiasing::Msaa4);
      ASSERT_EQ(a.rgba.size(), std::size_t(kW) * kH * 4);
      EXPECT_TRUE(a.rgba == b.rgba);
    }
}

// Where nothing is drawn an MSAA frame shows the multisampled backdrop
// resolved, which is not everywhere the single-sampled backdrop: the two
// differ by a level here and there at this size.
TEST(MsaaRect, WithNothingInViewTheFrameIsTheResolvedBackdrop) {
  const model::Model* head = bundledHead();
  if (!head) GTEST_SKIP() << "bundled head not present: " << bundledHeadPath();
  constexpr int kSize = 768;
  auto rect = offscreenRenderer(*head, 16, 16, render::CameraView::Front, render::Antialiasing::Msaa4);
  auto whole = offscreenRenderer(*head, 16, 16, render::CameraView::Front, render::Antialiasing::Msaa4);
  whole->renderer().setMsaaCharacterRect(false);
  const render::Camera framed = render::frameBounds(head->framingBounds(), render::CameraView::Front, 1.0f);
  render::Camera away = framed;  // 40 degrees aside: the head in front of the camera, out of the view
  away.view = glm::lookAt(framed.position, framed.position + 0.766f * framed.forward + 0.643f * framed.right, framed.up);
  image::Image ignored;
  ASSERT_TRUE(rect->renderPose(render::restPose(*head), ignored));
  const image::Image a = drawnByRenderer(*rect, away, kSize, kSize, render::Antialiasing::Msaa4);
  ASSERT_TRUE(whole->renderPose(render::restPose(*head), ignored));
  const image::Image b = drawnByRenderer(*whole, away, kSize, kSize, render::Antialiasing::Msaa4);
  ASSERT_EQ(a.rgba.size(), std::size_t(kSize) * kSize * 4);
  EXPECT_TRUE(a.rgba == b.rgba);
}

}  // namespace
}  // namespace facsrig::test
