// Rough edges a new user met, each reproduced as it was reported;
// every test here failed before its fix.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "input/device_hub.hpp"
#include "devices/replay_source.hpp"
#include "support/run_command.hpp"
#include "test_glb.hpp"

using namespace facsrig;
using namespace facsrig::core;
using namespace facsrig::input;
using namespace facsrig::devices;
using facsrig::test::Result;
using facsrig::test::runFacsrig;

namespace {

namespace fs = std::filesystem;
const std::string kSrc = FACSRIG_SOURCE_DIR;

bool has(const Result& r, const std::string& s) { return r.output.find(s) != std::string::npos; }

std::size_t count(const std::string& text, const std::string& s) {
  std::size_t n = 0;
  for (auto p = text.find(s); p != std::string::npos; p = text.find(s, p + 1)) ++n;
  return n;
}

ChannelId channelOf(const char* au) { return resolveAuKey(au)->front(); }

// The 4-fader box and its take, played on simulation time into a real controller.
struct BoxTake {
  AuController c;
  std::unique_ptr<DeviceHub> hub;
  BoxTake() {
    auto m = loadMapping(FACSRIG_APP_DATA "/fader4.json");
    if (auto* e = std::get_if<std::string>(&m)) ADD_FAILURE() << *e;
    std::vector<Mapping> ms{std::get<Mapping>(std::move(m))};
    hub = std::make_unique<DeviceHub>(std::move(ms), 60);
    auto r = ReplaySource::load(FACSRIG_APP_DATA "/take_hold.jsonl");
    if (auto* e = std::get_if<std::string>(&r)) ADD_FAILURE() << *e;
    hub->addSource(std::move(std::get<std::unique_ptr<ReplaySource>>(r)));
  }
  void tick() {
    hub->tick(c);
    c.tick();
  }
};

}  // namespace

// "A hold binding in a bank that is switched into never takes over."
TEST(RoughEdges, HoldBindingInASwitchedIntoBankTakesOver) {
  BoxTake take;
  const ChannelId au17 = channelOf("AU17");
  double maxAu17 = 0.0;
  for (int t = 0; t < 90; ++t) {  // 1.5 s: the take ends at 1.15 s
    take.tick();
    maxAu17 = std::max(maxAu17, take.c.target(au17));
  }
  ASSERT_NE(take.hub->engine("replay:box"), nullptr);
  EXPECT_EQ(take.hub->engine("replay:box")->bank().name, "mouth");
  // Fader 4 ends at 0x300 of 1023: 75 % of intensity 5, held.
  EXPECT_NEAR(take.c.target(au17), 5.0 * 0x300 / 1023.0, 1e-9);
  EXPECT_NEAR(maxAu17, 5.0 * 0x300 / 1023.0, 1e-9);
  EXPECT_EQ(take.c.owner(au17), kFirstDeviceSource);
}

// The same box with its fader up at the switch: the held peak from before the
// take-over is never written; bringing the fader down picks AU17 up at 0.
TEST(RoughEdges, HoldBindingNeverWritesAPeakItDidNotShow) {
  BoxTake take;
  const ChannelId au17 = channelOf("AU17");
  for (int t = 0; t < 30; ++t) {  // to 0.5 s: switched at 0.2 with fader 4 full, down at 0.4
    take.tick();
    EXPECT_EQ(take.c.target(au17), 0.0) << "tick " << t;
  }
}

// "An inverted fader writes its full value (AU4 = 5) at plug-in."
TEST(RoughEdges, InvertedFaderWritesNothingBeforeTheDevicesFirstReport) {
  BoxTake take;
  const ChannelId au4 = channelOf("AU4");
  for (int t = 0; t < 6; ++t) {  // plugged in at 0, first report at 0.1 s
    take.tick();
    ASSERT_NE(take.hub->engine("replay:box"), nullptr);
    EXPECT_EQ(take.c.target(au4), 0.0) << "tick " << t << ": written before any report";
  }
  take.tick();  // the first report: fader 4 full, inverted: AU4 0
  EXPECT_EQ(take.c.target(au4), 0.0);
}

// "render --openface F.csv --frames 60 ignores --frames."
TEST(RoughEdges, RenderOpenFaceStopsAtFrames) {
  const std::string dir = facsrig::test::tempDir() + "/of_frames";
  Result r = runFacsrig("render --openface " + kSrc + "/tests/data/session/openface_messy.csv --frames 2 --fps 30 --size 32x32 --out " + dir);
  ASSERT_EQ(r.status, 0) << r.output;
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.path().extension() == ".png";
  EXPECT_EQ(n, 2u) << r.output;
  EXPECT_TRUE(has(r, "render: 2 frames of ")) << r.output;
}

// "--video out.mp4 overwrites an existing file silently."
TEST(RoughEdges, VideoRefusesAnExistingFileUnlessOverwrite) {
  const std::string video = facsrig::test::tempDir() + "/exists.mp4";
  std::ofstream(video) << "keep me";
  const std::string args = "render --timeline " + kSrc + "/examples/surprise_then_smile.csv --size 32x32 --fps 10 --frames 3 --video " + video;
  Result r = runFacsrig(args);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(has(r, "facsrig render: --video " + video + ": the file exists; it is not overwritten (--overwrite replaces it)")) << r.output;
  std::ifstream in(video);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "keep me");
  // Frames in a directory: refused the same way, and --overwrite for both.
  const std::string dir = facsrig::test::tempDir() + "/frames_twice";
  const std::string pngArgs = "render --timeline " + kSrc + "/examples/surprise_then_smile.csv --size 32x32 --fps 10 --frames 2 --out " + dir;
  ASSERT_EQ(runFacsrig(pngArgs).status, 0);
  EXPECT_EQ(runFacsrig(pngArgs).status, 1);
  EXPECT_EQ(runFacsrig(pngArgs + " --overwrite").status, 0);
  if (!has(runFacsrig("render --help"), "--overwrite")) ADD_FAILURE() << "--overwrite is not documented in --help";
  if (std::system("command -v ffmpeg >/dev/null 2>&1") == 0) {
    Result o = runFacsrig(args + " --overwrite");
    EXPECT_EQ(o.status, 0) << o.output;
    EXPECT_GT(fs::file_size(video), 7u);
  }
}

// "--profile arkit on a character with only some ARKit shapes fails with 28
// 'morph target not in model' lines and no hint of --allow-missing."
TEST(RoughEdges, GenericProfileDrivesWhatACharacterHasAndSaysSoOnce) {
  facsrig::test::PanelScene s;
  s.targets = {"mouthSmileLeft", "mouthSmileRight", "jawOpen", "eyeBlinkLeft"};
  s.panelMoves = {{0.2f, 0, 0}, {0.2f, 0, 0}, {0, 0.1f, 0}, {0, 0, 0}};
  const std::string dir = facsrig::test::tempDir();
  const std::string glb = dir + "/partial_arkit.glb";
  ASSERT_TRUE(facsrig::test::writeFile(glb, facsrig::test::panelGlb(s)));
  Result r = runFacsrig("render --model " + glb + " --profile arkit --aus AU12=3,AU26=2 --size 32x32 --out " + dir + "/partial.png");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(count(r.output, "AU channels driven"), 1u) << r.output;
  EXPECT_TRUE(has(r, "profile arkit on " + glb + ": ")) << r.output;
  EXPECT_EQ(count(r.output, "not in model"), 0u) << r.output;
  EXPECT_TRUE(fs::exists(dir + "/partial.png"));
  // A profile of one's own still fails, with a few lines and the way out.
  fs::copy_file(kSrc + "/assets/profiles/arkit.json", dir + "/my_profile.json", fs::copy_options::overwrite_existing);
  Result own = runFacsrig("render --model " + glb + " --profile " + dir + "/my_profile.json --size 32x32 --out " + dir + "/own.png");
  EXPECT_EQ(own.status, 1) << own.output;
  EXPECT_LE(count(own.output, "not in model"), 5u) << own.output;
  EXPECT_TRUE(has(own, "... and ")) << own.output;
  EXPECT_TRUE(has(own, "--allow-missing")) << own.output;
  EXPECT_EQ(runFacsrig("render --model " + glb + " --profile " + dir + "/my_profile.json --allow-missing --size 32x32 --out " +
                       dir + "/own.png").status, 0);
  // None of ARKit's shapes: the wrong profile, not a partial character.
  facsrig::test::PanelScene none;
  const std::string bare = dir + "/no_arkit.glb";
  ASSERT_TRUE(facsrig::test::writeFile(bare, facsrig::test::panelGlb(none)));
  Result wrong = runFacsrig("render --model " + bare + " --profile arkit --size 32x32 --out " + dir + "/wrong.png");
  EXPECT_EQ(wrong.status, 1) << wrong.output;
  EXPECT_TRUE(has(wrong, "profile arkit drives nothing on " + bare)) << wrong.output;
}

// "--gamecontrollerdb missing.txt exits 0 with SDL's 'Invalid RWops'."
TEST(RoughEdges, MissingGameControllerDbIsAnError) {
  Result d = runFacsrig("devices --gamecontrollerdb /nonexistent/missing.txt");
  EXPECT_EQ(d.status, 1) << d.output;
  EXPECT_TRUE(has(d, "--gamecontrollerdb /nonexistent/missing.txt: cannot open file: No such file or directory")) << d.output;
  EXPECT_FALSE(has(d, "RWops")) << d.output;
  Result run = runFacsrig("--headless --no-devices --listen 127.0.0.1:0 --duration 0.1 --gamecontrollerdb /nonexistent/missing.txt");
  EXPECT_EQ(run.status, 1) << run.output;
  EXPECT_TRUE(has(run, "cannot open file: No such file or directory")) << run.output;
}
