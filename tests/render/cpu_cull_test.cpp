// Renderer's CPU culling (render/facing_cull.hpp) drops back faces before
// llvmpipe sees them: frames must be the same to the byte as with every
// triangle drawn, in every view, pose, antialiasing mode and transform kind
// (plain, mirrored, skinned), culled now or ahead of the frame.
#include <gtest/gtest.h>

#include <cstdlib>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "render/camera_orbit.hpp"

#include "bundled_head.hpp"
#include "render/offscreen_renderer.hpp"
#include "support/test_framebuffer.hpp"

namespace facsrig::test {
namespace {

std::unique_ptr<render::OffscreenRenderer> make(const model::Model& m, render::CameraView view, render::Antialiasing aa,
                                                bool culling) {
  auto r = offscreenRenderer(m, 192, 192, view, aa);
  r->renderer().setCpuCulling(culling);
  return r;
}

// Rest; a broad expression (every target somewhat, the jaw open); the same
// with the head turned and tilted (node 0 rotated).
std::vector<render::ModelPose> poses(const model::Model& m) {
  std::vector<render::ModelPose> p(3, render::restPose(m));
  p[1] = posedHead(m, 7);
  p[2] = p[1];
  p[2].rotation.resize(m.nodes.size(), glm::quat(1, 0, 0, 0));
  p[2].rotation[0] = glm::angleAxis(0.7f, glm::vec3(0, 1, 0)) * glm::angleAxis(0.3f, glm::vec3(1, 0, 0));
  return p;
}

// One frame of `pose` from each renderer (`next` told to the culled one only): the same bytes.
void expectSameFrame(render::OffscreenRenderer& culled, render::OffscreenRenderer& whole, const render::ModelPose& pose,
                     const render::ModelPose* next = nullptr) {
  image::Image a, b;
  ASSERT_TRUE(culled.renderPose(pose, a, nullptr, next));
  ASSERT_TRUE(whole.renderPose(pose, b));
  EXPECT_TRUE(a.rgba == b.rgba);
}

// Every view, mode and pose: culled against drawn whole, and something was culled.
void expectSameFrames(const model::Model& m, const char* what) {
  SCOPED_TRACE(what);
  for (auto view : {render::CameraView::Front, render::CameraView::ThreeQuarter, render::CameraView::Profile})
    for (auto aa : {render::Antialiasing::None, render::Antialiasing::Fxaa, render::Antialiasing::Msaa4}) {
      auto culled = make(m, view, aa, true), whole = make(m, view, aa, false);
      const auto ps = poses(m);
      for (std::size_t f = 0; f < ps.size(); ++f) {
        SCOPED_TRACE(testing::Message() << "view " << int(view) << " aa " << int(aa) << " pose " << f);
        expectSameFrame(*culled, *whole, ps[f]);
        EXPECT_GT(culled->renderer().stats().culledTriangles, int(m.triangleCount() / 6));
        EXPECT_EQ(whole->renderer().stats().culledTriangles, 0);
      }
    }
}

TEST(CpuCulling, DropsNothingThatShowsOnTheDefaultHead) {
  const model::Model* head = bundledHead();
  if (!head) GTEST_SKIP() << "bundled head not present: " << bundledHeadPath();
  expectSameFrames(*head, "as shipped");
}

TEST(CpuCulling, DropsNothingThatShowsWhenTheNodeMirrors) {
  const model::Model* head = bundledHead();
  if (!head) GTEST_SKIP() << "bundled head not present: " << bundledHeadPath();
  // A mirroring transform turns the fronts' winding: dropping by the
  // unmirrored rule would drop the visible side.
  model::Model m = *head;
  m.nodes[0].scale.x = -1.0f;
  expectSameFrames(m, "mirrored");
}

TEST(CpuCulling, DropsNothingThatShowsOnASkinnedHead) {
  const model::Model* head = bundledHead();
  if (!head) GTEST_SKIP() << "bundled head not present: " << bundledHeadPath();
  // The head skinned to one joint (node 1), which the pose turns: skinned
  // vertices are already in world space when they are culled.
  model::Model m = *head;
  ASSERT_GE(m.nodes.size(), 2u);
  for (auto& s : m.meshes[0].streams) {
    s.joints.assign(s.positions.size(), glm::u16vec4(0));
    s.weights.assign(s.positions.size(), glm::vec4(1, 0, 0, 0));
  }
  m.skins.push_back({"neck", {1}, {glm::mat4(1.0f)}});
  m.nodes[0].skin = 0;
  auto culled = make(m, render::CameraView::Front, render::Antialiasing::Fxaa, true);
  auto whole = make(m, render::CameraView::Front, render::Antialiasing::Fxaa, false);
  auto ps = poses(m);
  for (auto& p : ps) {
    p.rotation.resize(m.nodes.size(), glm::quat(1, 0, 0, 0));
    p.rotation[1] = glm::angleAxis(0.9f, glm::vec3(0, 1, 0));
  }
  for (std::size_t f = 0; f < ps.size(); ++f) {
    SCOPED_TRACE(f);
    expectSameFrame(*culled, *whole, ps[f]);
    EXPECT_GT(culled->renderer().stats().culledTriangles, int(m.triangleCount() / 6));
  }
}

TEST(CpuCulling, CulledAheadGivesTheSameFramesAlsoWhenTheViewChanges) {
  const model::Model* head = bundledHead();
  if (!head) GTEST_SKIP() << "bundled head not present: " << bundledHeadPath();
  const model::Model& m = *head;
  const auto ps = poses(m);
  // A sequence blended and culled one frame ahead, against one drawn whole
  // a frame at a time. Before frames 1 and 5 (whose weights differ from the
  // frame before, so they were culled ahead) the camera moves: what was
  // culled ahead for the old view must not be used.
  const std::vector<std::size_t> order{0, 1, 2, 1, 2, 0, 1};
  auto ahead = make(m, render::CameraView::Front, render::Antialiasing::Fxaa, true);
  auto whole = make(m, render::CameraView::Front, render::Antialiasing::Fxaa, false);
  for (std::size_t f = 0; f < order.size(); ++f) {
    SCOPED_TRACE(f);
    if (f == 1 || f == 5) {
      const auto view = f == 1 ? render::CameraView::ThreeQuarter : render::CameraView::Profile;
      ahead->setCamera(view);
      whole->setCamera(view);
    }
    expectSameFrame(*ahead, *whole, ps[order[f]], f + 1 < order.size() ? &ps[order[f + 1]] : nullptr);
  }
}

// `pose` drawn through Renderer::draw (the window's path) with `camera`.
image::Image drawn(render::OffscreenRenderer& r, const render::ModelPose& pose, const render::Camera& camera, int size) {
  image::Image scratch;
  EXPECT_TRUE(r.renderPose(pose, scratch));  // the context current, the pose set
  return drawnByRenderer(r, camera, size, size, render::Antialiasing::None);
}

TEST(CpuCulling, DropsNothingThatShowsWhenTheHeadCrossesTheViewsEdgesAndNearPlane) {
  const model::Model* head = bundledHead();
  if (!head) GTEST_SKIP() << "bundled head not present: " << bundledHeadPath();
  const model::Model& m = *head;
  // Close up and closer: the head runs past the sides, then through the
  // near plane, where llvmpipe clips and judges the pieces.
  auto r = make(m, render::CameraView::Front, render::Antialiasing::None, true);
  const auto ps = poses(m);
  const render::Camera framed = render::frameBounds(m.framingBounds(), render::CameraView::Front, 1.0f);
  const glm::vec3 center = m.framingBounds().center();
  for (float zoom : {2.5f, 6.0f, 12.0f})
    for (float yaw : {0.0f, 40.0f}) {
      SCOPED_TRACE(testing::Message() << "zoom " << zoom << " yaw " << yaw);
      render::Camera cam = render::orbitCamera(framed, center, yaw, 10.0f, zoom);
      // The framed projection's near plane lies just before the head: one
      // 60 % of the way to its centre, so that closing in cuts the face.
      cam.projection = glm::perspective(glm::radians(22.0f), 1.0f, 0.6f * glm::length(cam.position - center), 100.0f);
      r->renderer().setCpuCulling(true);
      const image::Image culled = drawn(*r, ps[1], cam, 160);
      const int dropped = r->renderer().stats().culledTriangles;
      r->renderer().setCpuCulling(false);
      const image::Image whole = drawn(*r, ps[1], cam, 160);
      EXPECT_TRUE(culled.rgba == whole.rgba);
      EXPECT_GT(dropped, 0);
    }
}

TEST(CpuCulling, ALargerFrameAndAShrinkToTheSameAspectCullAfresh) {
  const model::Model* head = bundledHead();
  if (!head) GTEST_SKIP() << "bundled head not present: " << bundledHeadPath();
  const model::Model& m = *head;
  // The margin is in pixels: what was culled for a large frame must not
  // serve a small one of the same shape (the clip matrix is the same).
  const auto ps = poses(m);
  auto culled = make(m, render::CameraView::ThreeQuarter, render::Antialiasing::None, true);
  auto whole = make(m, render::CameraView::ThreeQuarter, render::Antialiasing::None, false);
  for (int size : {1024, 96}) {
    SCOPED_TRACE(size);
    std::string error;
    ASSERT_TRUE(culled->resize(size, size, &error)) << error;
    ASSERT_TRUE(whole->resize(size, size, &error)) << error;
    expectSameFrame(*culled, *whole, ps[2]);
  }
}

TEST(CpuCulling, AWrongNextPoseOrASecondPoseBeforeTheDrawCullsAfresh) {
  const model::Model* head = bundledHead();
  if (!head) GTEST_SKIP() << "bundled head not present: " << bundledHeadPath();
  const model::Model& m = *head;
  const auto ps = poses(m);
  render::ModelPose turnedOnly = ps[1];  // ps[1]'s weights, the head turned: culled ahead for the wrong view
  turnedOnly.rotation.resize(m.nodes.size(), glm::quat(1, 0, 0, 0));
  turnedOnly.rotation[0] = glm::angleAxis(-1.2f, glm::vec3(0, 1, 0));
  auto r = make(m, render::CameraView::Front, render::Antialiasing::Fxaa, true);
  auto whole = make(m, render::CameraView::Front, render::Antialiasing::Fxaa, false);
  // Told the turned pose comes next; the pose that comes has other weights.
  expectSameFrame(*r, *whole, ps[0], &turnedOnly);
  expectSameFrame(*r, *whole, ps[2]);
  // Told the turned pose; ps[1] comes, with the same weights but unturned.
  expectSameFrame(*r, *whole, ps[0], &turnedOnly);
  expectSameFrame(*r, *whole, ps[1]);
  // Culled ahead for ps[1], which comes, but another pose is set before the
  // frame is drawn.
  image::Image scratch;
  ASSERT_TRUE(r->renderPose(ps[0], scratch, nullptr, &ps[1]));  // and its context current for the setPose
  r->renderer().setPose(ps[1]);
  expectSameFrame(*r, *whole, ps[0]);
}

TEST(CpuCulling, TurnedOffAndOnAgainDrawsWhatItShould) {
  const model::Model* head = bundledHead();
  if (!head) GTEST_SKIP() << "bundled head not present: " << bundledHeadPath();
  const model::Model& m = *head;
  const auto ps = poses(m);
  auto r = make(m, render::CameraView::ThreeQuarter, render::Antialiasing::None, true);
  auto whole = make(m, render::CameraView::ThreeQuarter, render::Antialiasing::None, false);
  image::Image reference, a;
  ASSERT_TRUE(whole->renderPose(ps[1], reference));
  for (bool on : {true, false, true, false}) {
    SCOPED_TRACE(on);
    r->renderer().setCpuCulling(on);
    ASSERT_TRUE(r->renderPose(ps[1], a));
    EXPECT_TRUE(a.rgba == reference.rgba);
    EXPECT_EQ(r->renderer().stats().culledTriangles > 0, on);
  }
}

// The window's path (Renderer::draw) culls at the centres only what is
// sampled once per pixel: not an MSAA frame, and not a frame drawn into a
// multisampled framebuffer without antialiasing of its own.
TEST(CpuCulling, TheWindowsPathCullsAtTheCentresOnlyWhatIsSampledOnce) {
  const model::Model* head = bundledHead();
  if (!head) GTEST_SKIP() << "bundled head not present: " << bundledHeadPath();
  const model::Model& m = *head;
  const auto ps = poses(m);
  auto r = make(m, render::CameraView::Front, render::Antialiasing::None, true);
  const render::Camera cam = render::frameBounds(m.framingBounds(), render::CameraView::ThreeQuarter, 1.0f);
  image::Image scratch;
  ASSERT_TRUE(r->renderPose(ps[1], scratch));  // the context current, the pose set
  for (auto aa : {render::Antialiasing::Msaa4, render::Antialiasing::None}) {
    SCOPED_TRACE(int(aa));
    r->renderer().setCpuCulling(true);
    const image::Image culled = drawnByRenderer(*r, cam, 160, 160, aa);
    EXPECT_GT(r->renderer().stats().culledTriangles, 0);
    r->renderer().setCpuCulling(false);
    EXPECT_TRUE(culled.rgba == drawnByRenderer(*r, cam, 160, 160, aa).rgba);
  }
  // Drawn without antialiasing into a 4x multisampled framebuffer, resolved.
  const render::GlApi& gl = r->glApi();
  const auto resolved = [&](bool culling) {
    r->renderer().setCpuCulling(culling);
    const TestFramebuffer multi(gl, 160, 160, 4), single(gl, 160, 160);
    std::string error;
    EXPECT_TRUE(r->renderer().draw(cam, 160, 160, multi.id(), render::Antialiasing::None, &error)) << error;
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, multi.id());
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, single.id());
    gl.BlitFramebuffer(0, 0, 160, 160, 0, 0, 160, 160, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    image::Image out;
    r->renderer().readPixels(single.id(), 160, 160, out.rgba);
    return out;
  };
  const image::Image culled = resolved(true);
  EXPECT_GT(r->renderer().stats().culledTriangles, 0);
  EXPECT_TRUE(culled.rgba == resolved(false).rgba);
}

// Far from the origin the culling's window positions may disagree with
// llvmpipe's by more than its margins allow (facing_cull.hpp): then nothing
// is culled, and the frame is still the one drawn whole.
TEST(CpuCulling, LeavesEverythingToLlvmpipeWhereItsProjectionCouldDisagree) {
  const model::Model* head = bundledHead();
  if (!head) GTEST_SKIP() << "bundled head not present: " << bundledHeadPath();
  image::Image atOrigin;
  for (float offset : {0.0f, 20.0f}) {
    SCOPED_TRACE(offset);
    model::Model m = *head;
    for (auto& n : m.nodes) n.translation.x += offset;  // the head and the framing node
    auto culled = make(m, render::CameraView::Front, render::Antialiasing::None, true);
    auto whole = make(m, render::CameraView::Front, render::Antialiasing::None, false);
    expectSameFrame(*culled, *whole, poses(m)[1]);
    image::Image frame;
    ASSERT_TRUE(whole->renderPose(poses(m)[1], frame));
    if (offset == 0.0f) {
      EXPECT_GT(culled->renderer().stats().culledTriangles, 0);
      atOrigin = frame;
    } else {
      EXPECT_EQ(culled->renderer().stats().culledTriangles, 0);
      // The head is in view there too: nearly the frame at the origin.
      int far = 0;
      for (std::size_t i = 0; i < frame.rgba.size(); ++i) far += std::abs(int(frame.rgba[i]) - int(atOrigin.rgba[i])) > 8;
      EXPECT_LT(far, int(frame.rgba.size() / 100));
    }
  }
}

// Single-sampled frames also lose the front faces between the pixel centres
// (facing_cull.hpp); multisampled ones keep them (their samples lie
// elsewhere). Odd sizes put the centres on whole window positions, even
// ones half a pixel off; both are checked against frames drawn whole, and
// a switch from FXAA to MSAA and back on one renderer culls afresh.
TEST(CpuCulling, SingleSampledFramesAlsoLoseWhatFallsBetweenThePixelCentres) {
  const model::Model* head = bundledHead();
  if (!head) GTEST_SKIP() << "bundled head not present: " << bundledHeadPath();
  const model::Model& m = *head;
  const auto ps = poses(m);
  int single = 0, multi = 0;
  for (auto [w, h] : {std::pair{191, 157}, std::pair{160, 161}, std::pair{192, 192}}) {
    SCOPED_TRACE(testing::Message() << w << "x" << h);
    for (auto aa : {render::Antialiasing::None, render::Antialiasing::Fxaa, render::Antialiasing::Msaa4}) {
      auto culled = make(m, render::CameraView::ThreeQuarter, aa, true);
      auto whole = make(m, render::CameraView::ThreeQuarter, aa, false);
      std::string error;
      ASSERT_TRUE(culled->resize(w, h, &error)) << error;
      ASSERT_TRUE(whole->resize(w, h, &error)) << error;
      expectSameFrame(*culled, *whole, ps[1], &ps[2]);
      expectSameFrame(*culled, *whole, ps[2]);  // culled ahead
      if (w == 192 && aa != render::Antialiasing::Fxaa)
        (aa == render::Antialiasing::Msaa4 ? multi : single) = culled->renderer().stats().culledTriangles;
    }
  }
  EXPECT_GT(single, multi + multi / 50) << "between the centres: at 192x192 many of the head's small triangles";
  // Culled ahead for an FXAA frame, then the next pose comes as MSAA: the
  // list culled ahead at the centres must not serve it.
  {
    auto r = make(m, render::CameraView::Front, render::Antialiasing::Fxaa, true);
    auto msaa = make(m, render::CameraView::Front, render::Antialiasing::Msaa4, false);
    image::Image scratch;
    ASSERT_TRUE(r->renderPose(ps[0], scratch, nullptr, &ps[1]));
    r->setAntialiasing(render::Antialiasing::Msaa4);
    expectSameFrame(*r, *msaa, ps[1]);
  }
  auto r = make(m, render::CameraView::Front, render::Antialiasing::Fxaa, true);
  auto fxaa = make(m, render::CameraView::Front, render::Antialiasing::Fxaa, false);
  auto msaa = make(m, render::CameraView::Front, render::Antialiasing::Msaa4, false);
  for (auto aa : {render::Antialiasing::Fxaa, render::Antialiasing::Msaa4, render::Antialiasing::Fxaa}) {
    SCOPED_TRACE(int(aa));
    r->setAntialiasing(aa);
    expectSameFrame(*r, aa == render::Antialiasing::Fxaa ? *fxaa : *msaa, ps[1]);
  }
}

}  // namespace
}  // namespace facsrig::test
