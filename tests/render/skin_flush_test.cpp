// The skin's scene is flushed to llvmpipe's rasterisers before the rest of
// the frame is drawn (Renderer::setSkinFlush): the frame must be the same to
// the byte as one drawn as a single scene, offscreen and through
// Renderer::draw, in every view and antialiasing mode, at rest and posed.
// And the rasteriser thread count the renderer chooses for Mesa.
#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>
#include <string>
#include <thread>

#include "bundled_head.hpp"
#include "render/camera.hpp"
#include "render/offscreen_renderer.hpp"
#include "render/rasteriser_threads.hpp"

namespace facsrig::test {
namespace {

TEST(SkinFlush, TheFrameIsTheSameAsOneScene) {
  const model::Model* head = bundledHead();
  if (!head) GTEST_SKIP() << "bundled head not present: " << bundledHeadPath();
  render::ModelPose posed = render::restPose(*head);
  for (std::size_t t = 0; t < posed.weights[0].size(); ++t) posed.weights[0][t] = float((t * 3) % 10) * 0.1f;
  for (auto view : {render::CameraView::Front, render::CameraView::ThreeQuarter, render::CameraView::Profile})
    for (auto aa : {render::Antialiasing::None, render::Antialiasing::Fxaa, render::Antialiasing::Msaa4}) {
      SCOPED_TRACE(testing::Message() << "view " << int(view) << " aa " << int(aa));
      auto flushed = offscreenRenderer(*head, 160, 160, view, aa), whole = offscreenRenderer(*head, 160, 160, view, aa);
      whole->renderer().setSkinFlush(false);  // flushed: the default
      for (const render::ModelPose& pose : {render::restPose(*head), posed}) {
        image::Image a, b;
        ASSERT_TRUE(flushed->renderPose(pose, a));
        ASSERT_TRUE(whole->renderPose(pose, b));
        EXPECT_TRUE(a.rgba == b.rgba);
        // The live window's path: into a framebuffer of the caller's.
        const render::Camera camera = render::frameBounds(head->framingBounds(), view, 1.0f);
        ASSERT_TRUE(flushed->renderPose(pose, a));
        const image::Image fa = drawnByRenderer(*flushed, camera, 160, 160, aa);
        ASSERT_TRUE(whole->renderPose(pose, b));
        const image::Image fb = drawnByRenderer(*whole, camera, 160, 160, aa);
        EXPECT_TRUE(fa.rgba == fb.rgba);
        EXPECT_GT(fa.rgba.size(), 0u);
      }
    }
}

// Sets or clears LP_NUM_THREADS for one test and puts it back after.
class ThreadsSetting {
 public:
  ThreadsSetting() {
    if (const char* v = std::getenv("LP_NUM_THREADS")) saved_ = v;
  }
  ~ThreadsSetting() {
    if (saved_) setenv("LP_NUM_THREADS", saved_->c_str(), 1);
    else unsetenv("LP_NUM_THREADS");
  }

 private:
  std::optional<std::string> saved_;
};

TEST(RasteriserThreads, OneMoreThanTheCpusAndNoneChosenForOne) {
  EXPECT_EQ(render::rasteriserThreadsFor(1), 0);
  EXPECT_EQ(render::rasteriserThreadsFor(0), 0);
  EXPECT_EQ(render::rasteriserThreadsFor(2), 3);
  EXPECT_EQ(render::rasteriserThreadsFor(16), 17);
  const int cpus = render::usableCpus();
  EXPECT_GE(cpus, 1);
  const unsigned online = std::thread::hardware_concurrency();
  if (online > 0) {
    EXPECT_LE(cpus, int(online));
  }
}

TEST(RasteriserThreads, TheEnvironmentsSettingWins) {
  ThreadsSetting restore;
  setenv("LP_NUM_THREADS", "7", 1);
  render::chooseRasteriserThreads();
  EXPECT_STREQ(std::getenv("LP_NUM_THREADS"), "7");
  EXPECT_STREQ(render::rasteriserThreadsSetting(), "7");

  unsetenv("LP_NUM_THREADS");
  EXPECT_STREQ(render::rasteriserThreadsSetting(), "Mesa's default");
  render::chooseRasteriserThreads();
  const int chosen = render::rasteriserThreadsFor(render::usableCpus());
  if (chosen == 0) {
    EXPECT_EQ(std::getenv("LP_NUM_THREADS"), nullptr);
  } else {
    EXPECT_STREQ(std::getenv("LP_NUM_THREADS"), std::to_string(chosen).c_str());
  }
}

}  // namespace
}  // namespace facsrig::test
