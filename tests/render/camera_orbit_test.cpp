// Orbiting and zooming a framed camera (render/camera_orbit.hpp): the
// character stays between the depth planes at every zoom the panel offers,
// and the framing (field of view, aspect) is kept.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat4x4.hpp>

#include "render/camera.hpp"
#include "render/camera_orbit.hpp"

namespace facsrig::test {
namespace {

// A head-sized box, as framingBounds gives for the bundled head.
model::Bounds headBox() {
  model::Bounds b;
  b.min = glm::vec3(-0.09f, 1.45f, -0.11f);
  b.max = glm::vec3(0.09f, 1.72f, 0.12f);
  b.empty = false;
  return b;
}

// Clip-space depth of a point: inside the planes when |z| <= w.
bool betweenDepthPlanes(const render::Camera& c, const glm::vec3& p) {
  const glm::vec4 clip = c.projection * c.view * glm::vec4(p, 1.0f);
  return clip.w > 0.0f && clip.z >= -clip.w && clip.z <= clip.w;
}

TEST(CameraOrbit, TheCharacterStaysBetweenTheDepthPlanesAtEveryZoom) {
  const model::Bounds box = headBox();
  const render::Camera framed = render::frameBounds(box, render::CameraView::Front, 16.0f / 9.0f);
  for (float zoom : {0.5f, 0.8f, 1.0f, 1.3f, 2.0f, 2.5f, 3.0f, 4.0f})  // the panel's range: 0.5-4
    for (float yaw : {0.0f, 35.0f, -90.0f, 180.0f})
      for (float pitch : {-80.0f, 10.0f, 80.0f}) {
        SCOPED_TRACE(testing::Message() << "zoom " << zoom << " yaw " << yaw << " pitch " << pitch);
        const render::Camera c = render::orbitCamera(framed, box.center(), yaw, pitch, zoom);
        for (int k = 0; k < 8; ++k) {
          const glm::vec3 corner{(k & 1) ? box.max.x : box.min.x, (k & 2) ? box.max.y : box.min.y,
                                 (k & 4) ? box.max.z : box.min.z};
          EXPECT_TRUE(betweenDepthPlanes(c, corner)) << "corner " << k;
        }
        EXPECT_FLOAT_EQ(c.projection[0][0], framed.projection[0][0]);  // the field of view and aspect
        EXPECT_FLOAT_EQ(c.projection[1][1], framed.projection[1][1]);
      }
}

TEST(CameraOrbit, PlacedBesideThePanelAfterwardsTheDepthPlanesStay) {
  const model::Bounds box = headBox();
  const render::Camera framed = render::frameBounds(box, render::CameraView::Front, 860.0f / 720.0f);
  const render::Camera placed = render::placeInRegion(render::orbitCamera(framed, box.center(), 30.0f, 0.0f, 2.0f), 420, 860, 1280);
  for (int k = 0; k < 8; ++k) {
    const glm::vec3 corner{(k & 1) ? box.max.x : box.min.x, (k & 2) ? box.max.y : box.min.y, (k & 4) ? box.max.z : box.min.z};
    EXPECT_TRUE(betweenDepthPlanes(placed, corner)) << "corner " << k;
  }
}

TEST(CameraOrbit, AnOrthographicProjectionIsLeftAsItIs) {
  const model::Bounds box = headBox();
  render::Camera framed = render::frameBounds(box, render::CameraView::Front, 1.0f);
  framed.projection = glm::ortho(-0.2f, 0.2f, -0.2f, 0.2f, 0.1f, 5.0f);
  const render::Camera c = render::orbitCamera(framed, box.center(), 0.0f, 0.0f, 2.0f);
  EXPECT_TRUE(c.projection == framed.projection);
}

TEST(CameraOrbit, CloserThanTheCharacterTheNearPlaneStaysInFrontOfTheCamera) {
  const model::Bounds box = headBox();
  const render::Camera framed = render::frameBounds(box, render::CameraView::Front, 1.0f);
  const render::Camera c = render::orbitCamera(framed, box.center(), 0.0f, 0.0f, 10.0f);
  EXPECT_TRUE(betweenDepthPlanes(c, box.center()));
  // Just in front of the camera: still drawn (the near plane is 5 % of the way to the centre).
  EXPECT_TRUE(betweenDepthPlanes(c, c.position + c.forward * (0.1f * glm::length(box.center() - c.position))));
}

TEST(CameraOrbit, AZoomOfOneOnlyTurns) {
  const model::Bounds box = headBox();
  const render::Camera framed = render::frameBounds(box, render::CameraView::ThreeQuarter, 1.0f);
  const render::Camera c = render::orbitCamera(framed, box.center(), 20.0f, 0.0f, 1.0f);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(c.projection[i][j], framed.projection[i][j], 1e-5f) << i << "," << j;
  EXPECT_NEAR(glm::length(c.position - box.center()), glm::length(framed.position - box.center()), 1e-5f);
}

// A wide, shallow model (a relief, a mask on a plate): framed from the
// front its depth is small, so planes fitted to that depth alone cut it
// once the panel turns it side on.
TEST(CameraOrbit, AWideShallowModelTurnedSideOnStaysBetweenTheDepthPlanes) {
  model::Bounds plate;
  plate.min = glm::vec3(-0.5f, 1.0f, -0.01f);
  plate.max = glm::vec3(0.5f, 1.6f, 0.01f);
  plate.empty = false;
  for (render::CameraView view : {render::CameraView::Front, render::CameraView::ThreeQuarter, render::CameraView::Profile}) {
    const render::Camera framed = render::frameBounds(plate, view, 1.0f);
    for (float zoom : {0.5f, 1.0f, 2.0f, 4.0f})
      for (float yaw : {0.0f, 45.0f, 90.0f, -90.0f, 180.0f})
        for (float pitch : {-80.0f, 0.0f, 80.0f}) {
          SCOPED_TRACE(testing::Message() << "view " << int(view) << " zoom " << zoom << " yaw " << yaw << " pitch " << pitch);
          const render::Camera c = render::orbitCamera(framed, plate.center(), yaw, pitch, zoom);
          for (int k = 0; k < 8; ++k) EXPECT_TRUE(betweenDepthPlanes(c, plate.corner(k))) << "corner " << k;
        }
  }
}

// What the sphere adds is only ever room: a box as deep as it is wide keeps
// the planes it had (so the bundled head's frames are unchanged).
TEST(CameraOrbit, AHeadShapedBoxKeepsItsFramedDepthPlanes) {
  const model::Bounds box = headBox();
  for (render::CameraView view : {render::CameraView::Front, render::CameraView::ThreeQuarter, render::CameraView::Profile}) {
    const render::Camera c = render::frameBounds(box, view, 1.0f);
    const float dist = glm::length(c.position - box.center());
    float halfD = 0.0f;
    for (int k = 0; k < 8; ++k) halfD = std::max(halfD, std::abs(glm::dot(box.corner(k) - box.center(), c.forward)));
    const glm::mat4 expected = glm::perspective(glm::radians(22.0f), 1.0f, std::max(dist - halfD * 2.5f, dist * 0.05f),
                                                dist + halfD * 3.0f + 0.01f);
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) EXPECT_NEAR(c.projection[i][j], expected[i][j], 1e-5f) << int(view) << ": " << i << "," << j;
  }
}

}  // namespace
}  // namespace facsrig::test
