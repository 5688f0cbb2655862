// The panel in the real facsrig binary: --panel opens it in the live window
// (SDL's offscreen driver) and --screenshot shows it beside the face.
#include <gtest/gtest.h>

#include <filesystem>

#include "image/image.hpp"
#include "support/run_command.hpp"

namespace facsrig {
using namespace facsrig::image;
namespace {

// Mean brightness of a column band [x0, x1) of the image.
double bandMean(const Image& im, int x0, int x1) {
  double sum = 0.0;
  for (int y = 0; y < im.height; ++y)
    for (int x = x0; x < x1; ++x)
      for (int c = 0; c < 3; ++c) sum += im.rgba[(std::size_t(y) * im.width + x) * 4 + c];
  return sum / (3.0 * im.height * (x1 - x0));
}

Image shoot(const std::string& options, const std::string& name) {
  const std::string dir = ::testing::TempDir();
  const std::string path = dir + "/" + name;
  std::filesystem::remove(path);
  const auto r = test::runFacsrig(options + " --window-size 640x360 --listen 127.0.0.1:0 --seed 3 --no-idle --duration 1 "
                                            "--panel-dir " + dir + " --screenshot " + path,
                                  "SDL_VIDEODRIVER=offscreen ");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find(" fps), "), std::string::npos) << r.output;  // the rate line
  std::string error;
  auto im = readPng(path, &error);
  EXPECT_TRUE(im) << error << "\n" << r.output;
  return im ? *im : Image{};
}

TEST(PanelCli, TheScreenshotShowsThePanelBesideTheFace) {
  const Image with = shoot("--panel", "panel.png"), without = shoot("", "face.png");
  ASSERT_EQ(with.width, 640);
  ASSERT_EQ(without.width, 640);
  // The panel (dark, at least 260 points wide) covers the left band; the face
  // moved right, so the right band changed too but still has the face.
  const double panelBand = bandMean(with, 20, 240), faceBand = bandMean(without, 20, 240);
  EXPECT_GT(std::abs(panelBand - faceBand), 5.0) << panelBand << " vs " << faceBand;
  EXPECT_GT(bandMean(with, 400, 560), 5.0);
}

TEST(PanelCli, RefusesAPanelDirectoryThatIsNotOne) {
  const auto r = test::runFacsrig("--headless --listen 127.0.0.1:0 --duration 0.1 --panel-dir /nonexistent/dir");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("--panel-dir /nonexistent/dir: not a directory"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace facsrig
