// The rasteriser thread count the renderer chooses for llvmpipe
// (render/rasteriser_threads.hpp), and that the environment's wins.
#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>
#include <string>

#include "render/rasteriser_threads.hpp"

namespace facsrig::test {
namespace {

// Puts LP_NUM_THREADS back as it was when the test started.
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

TEST(RasteriserThreads, OneMoreThanTheCpusNoneChosenForOneAndAtMostSixteen) {
  EXPECT_EQ(render::rasteriserThreadsFor(1), 0);
  EXPECT_EQ(render::rasteriserThreadsFor(0), 0);
  EXPECT_EQ(render::rasteriserThreadsFor(2), 3);
  EXPECT_EQ(render::rasteriserThreadsFor(8), 9);
  EXPECT_EQ(render::rasteriserThreadsFor(15), 16);
  EXPECT_EQ(render::rasteriserThreadsFor(64), 16);
  EXPECT_GE(render::usableCpus(), 1);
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
