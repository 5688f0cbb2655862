// `facsrig render` and `facsrig inspect` end to end: the real binary, real
// files, exit codes and messages.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "image/image.hpp"
#include "support/run_command.hpp"
#include "test_glb.hpp"

namespace facsrig::test {
namespace {

Result facsrig(const std::string& args, const std::string& env = "") {
  // Built-in profiles (arkit) come from the source tree's assets.
  return runFacsrig(args, env + " FACSRIG_ASSETS='" + std::string(FACSRIG_SOURCE_ASSETS) + "' ");
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string arkitModel() {
  PanelScene s;
  s.sparse = true;
  s.targets.clear();
  s.panelMoves.clear();
  for (const auto& n : arkitNames()) {
    s.targets.push_back(spell(n, ArkitSpelling::Ict));
    s.panelMoves.push_back(n == "mouthSmileLeft" ? glm::vec3(0.3f, 0, 0) : glm::vec3(0));
  }
  const std::string path = tempDir() + "/arkit_ict.glb";
  writeFile(path, panelGlb(s));
  return path;
}

TEST(RenderCli, SameCommandWritesSamePng) {
  const std::string model = arkitModel(), a = tempDir() + "/a.png", b = tempDir() + "/b.png", c = tempDir() + "/c.png";
  const std::string args = "render --model " + model + " --profile arkit --size 64x48 --aus AU12=4 --seed 3 --out ";
  Result r1 = facsrig(args + a), r2 = facsrig(args + b), r3 = facsrig("render --model " + model +
                                                                " --profile arkit --size 64x48 --out " + c);
  ASSERT_EQ(r1.status, 0) << r1.output;
  ASSERT_EQ(r2.status, 0) << r2.output;
  ASSERT_EQ(r3.status, 0) << r3.output;
  const std::string pa = slurp(a);
  EXPECT_EQ(pa.substr(1, 3), "PNG");
  EXPECT_EQ(pa, slurp(b));
  EXPECT_NE(pa, slurp(c)) << "AU12 made no difference";
}

TEST(RenderCli, SequenceWritesNumberedFrames) {
  const std::string dir = tempDir() + "/seq";
  Result r = facsrig("render --model " + arkitModel() + " --profile arkit --size 32x32 --aus AU12=3 --frames 3 --fps 10 --seed 1 --out " + dir);
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* f : {"frame_000000.png", "frame_000001.png", "frame_000002.png"})
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + f)) << f;
  // Like --timeline: frames are never overwritten.
  Result again = facsrig("render --model " + arkitModel() + " --profile arkit --size 32x32 --aus AU12=3 --frames 3 --fps 10 --seed 1 --out " + dir);
  EXPECT_EQ(again.status, 1);
  EXPECT_NE(again.output.find("already holds frame_000000.png; frames are never overwritten"), std::string::npos) << again.output;
}

TEST(RenderCli, BadInputsFailWithClearMessages) {
  const std::string out = tempDir() + "/never.png";
  Result missing = facsrig("render --model /nonexistent.glb --profile arkit --out " + out);
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.output.find("/nonexistent.glb: cannot open file: No such file or directory"), std::string::npos) << missing.output;

  const std::string junk = tempDir() + "/junk.glb";
  writeFile(junk, {'g', 'l', 'T', 'F', 2, 0, 0, 0, 200, 0, 0, 0});
  Result truncated = facsrig("render --model " + junk + " --profile arkit --out " + out);
  EXPECT_EQ(truncated.status, 1);
  EXPECT_NE(truncated.output.find("truncated GLB"), std::string::npos) << truncated.output;

  // The panel scene lacks ARKit's targets: the profile's own path is named.
  const std::string panel = tempDir() + "/panel.glb";
  writeFile(panel, panelGlb({}));
  Result absent = facsrig("render --model " + panel + " --profile arkit --out " + out);
  EXPECT_EQ(absent.status, 1);
  EXPECT_NE(absent.output.find("/channels/AU12L/targets/mouthSmileLeft: morph target \"mouthSmileLeft\" not in model panel.glb"),
            std::string::npos)
      << absent.output;

  Result badAu = facsrig("render --model " + panel + " --aus AU99=3 --out " + out);
  EXPECT_EQ(badAu.status, 2);
  EXPECT_NE(badAu.output.find("'AU99=3': unknown AU"), std::string::npos) << badAu.output;
  Result badSize = facsrig("render --model " + panel + " --size 0x10 --out " + out);
  EXPECT_EQ(badSize.status, 2);
  Result badCamera = facsrig("render --model " + panel + " --camera top --out " + out);
  EXPECT_EQ(badCamera.status, 2);
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(InspectCli, ListsTargetsNodesAndDrivableAus) {
  Result r = facsrig("inspect " + arkitModel() + " --profile arkit");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("morph targets"), std::string::npos);
  EXPECT_NE(r.output.find("mouthSmile_L"), std::string::npos);
  EXPECT_NE(r.output.find("head  [mesh panel]"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("can drive"), std::string::npos);
  EXPECT_NE(r.output.find("AU12L"), std::string::npos);
  EXPECT_NE(r.output.find("mouthSmileLeft = mouthSmile_L"), std::string::npos) << r.output;
  // Head turns are not in the ARKit profile.
  const auto notIn = r.output.find("not in the profile");
  ASSERT_NE(notIn, std::string::npos);
  EXPECT_NE(r.output.find("AU51", notIn), std::string::npos);

  Result bad = facsrig("inspect /nonexistent.glb");
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.output.find("cannot open file: No such file"), std::string::npos);
}

// A skinned character from the command line: inspect names its skin and
// joints (what a profile poses), render turns a joint through the profile.
TEST(InspectCli, SkinnedCharacterShowsItsJointsAndRenderPosesThem) {
  GlbBuilder b;
  skinnedBar(b);
  const std::string glb = tempDir() + "/bar.glb", profile = tempDir() + "/bar-profile.json";
  ASSERT_TRUE(writeFile(glb, b.build()));
  const std::string text =
      R"({"format": "facsrig-profile/1", "channels": {"AU51": {"rotate": [{"node": "tip", "axis": [0, 0, 1], "degrees": 90}]}}})";
  ASSERT_TRUE(writeFile(profile, std::vector<std::uint8_t>(text.begin(), text.end())));
  Result r = facsrig("inspect " + glb);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("bar  [mesh bar]  [skin bones, 2 joints]"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("tip  (joint)"), std::string::npos) << r.output;
  const std::string rest = tempDir() + "/bar-rest.png", turned = tempDir() + "/bar-turned.png";
  ASSERT_EQ(facsrig("render --model " + glb + " --profile " + profile + " --size 96x96 --aa none --out " + rest).status, 0);
  Result t = facsrig("render --model " + glb + " --profile " + profile + " --aus AU51=5 --size 96x96 --aa none --out " + turned);
  ASSERT_EQ(t.status, 0) << t.output;
  const std::string a = slurp(rest), c = slurp(turned);
  ASSERT_FALSE(a.empty());
  EXPECT_NE(a, c);  // the pixel-level checks are Render.SkinnedMeshFollowsItsJoints
}

// The live window through SDL's offscreen video driver (EGL, no X server):
// the real window code path, closed by --duration, its last frame saved.
TEST(WindowCli, ShowsTheCharacterAndStopsCleanly) {
  const std::string shot = tempDir() + "/window.png", none = tempDir() + "/headless.png";
  const std::string args = "--model " + arkitModel() + " --profile arkit --listen 127.0.0.1:0 --seed 2 --duration 0.5 --overlay --screenshot ";
  Result r = facsrig(args + shot, "SDL_VIDEODRIVER=offscreen");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("window: "), std::string::npos) << r.output;
  const std::string png = slurp(shot);
  ASSERT_GT(png.size(), 100u) << r.output;
  EXPECT_EQ(png.substr(1, 3), "PNG");
  // The frame reached the window (it is drawn in a framebuffer of the
  // renderer's own, then copied): a grey backdrop in the corner and
  // something else in the middle.
  std::string error;
  const auto image = image::readPng(shot, &error);
  ASSERT_TRUE(image) << error;
  const auto pixel = [&](int x, int y) {
    const std::uint8_t* p = image->rgba.data() + (std::size_t(y) * std::size_t(image->width) + std::size_t(x)) * 4;
    return std::array<int, 4>{p[0], p[1], p[2], p[3]};
  };
  const auto corner = pixel(image->width - 2, image->height - 2), middle = pixel(image->width / 2, image->height / 2);
  EXPECT_GT(corner[0], 60);
  EXPECT_LT(std::abs(corner[0] - corner[1]) + std::abs(corner[1] - corner[2]), 20) << "the backdrop is a neutral grey";
  EXPECT_NE(middle, corner);
  Result headless = facsrig("--headless " + args + none, "SDL_VIDEODRIVER=offscreen");
  ASSERT_EQ(headless.status, 0) << headless.output;
  EXPECT_FALSE(std::filesystem::exists(none)) << "--headless opened a window";
}

// --render-scale: the face drawn at a share of the window's pixels and
// scaled up (the pixels: RenderScale.*), or picked each moment (auto); a
// value out of range is refused before anything opens.
TEST(WindowCli, DrawsTheFaceAtAShareOfItsPixelsWhenAsked) {
  // Without idle motion the face holds still, so two runs give the same frame.
  const std::string args =
      "--model " + arkitModel() + " --profile arkit --listen 127.0.0.1:0 --no-idle --duration 0.5 --window-size 320x240 ";
  std::string shots[4];
  const char* scales[4] = {"1", "1", "0.5", "auto"};
  for (int i = 0; i < 4; ++i) {
    SCOPED_TRACE(scales[i]);
    shots[i] = tempDir() + "/scale-" + std::to_string(i) + ".png";
    Result r = facsrig(args + "--render-scale " + scales[i] + " --screenshot " + shots[i], "SDL_VIDEODRIVER=offscreen");
    ASSERT_EQ(r.status, 0) << r.output;
    std::string error;
    const auto image = image::readPng(shots[i], &error);
    ASSERT_TRUE(image) << error;
    EXPECT_EQ(image->width, 320);  // the window's size, whatever the face was drawn at
    EXPECT_EQ(image->height, 240);
  }
  EXPECT_EQ(slurp(shots[0]), slurp(shots[1]));
  EXPECT_NE(slurp(shots[0]), slurp(shots[2]));
  for (const char* bad : {"0.1", "1.5", "half", "0.5x", ""}) {
    SCOPED_TRACE(bad);
    Result r = facsrig(args + "--render-scale '" + bad + "'", "SDL_VIDEODRIVER=offscreen");
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.output.find("--render-scale: must be auto or a number from 0.25 to 1"), std::string::npos) << r.output;
  }
}

}  // namespace
}  // namespace facsrig::test
