// The panel driven with synthetic SDL mouse and keyboard events on a real
// window (SDL's offscreen driver, llvmpipe) over a real RigRuntime: what the
// clicks do is checked in the engine, through the same `get` a UDP script uses.
#include <CLI/CLI.hpp>
#include <SDL.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <fstream>
#include <future>
#include <filesystem>
#include <functional>
#include <glm/geometric.hpp>
#include <thread>

#include "core/au_catalog.hpp"
#include "render/camera_orbit.hpp"
#include "plugins/panel/file_listing.hpp"
#include "plugins/panel/panel_front_end.hpp"
#include "plugins/panel/panel_plugin.hpp"
#include "plugins/panel/panel_pointer.hpp"
#include "session/performance.hpp"
#include "core/presets.hpp"
#include "runtime/rig_runtime.hpp"
#include "support/plugin_rig.hpp"
#include "render/sdl_window.hpp"
#include "session/timeline_player.hpp"

namespace facsrig {
using namespace facsrig::core;
using namespace facsrig::render;
using namespace facsrig::plugins::panel;
using namespace facsrig::session;
using namespace facsrig::runtime;
namespace {

namespace fs = std::filesystem;

class PanelTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("facsrig-panel-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    plugin_ = makePanelPlugin();
    plugin_->addOptions(app_);
    const std::string d = dir_.string();
    const char* argv[] = {"facsrig", "--panel", "--panel-dir", d.c_str()};
    app_.parse(4, argv);
    std::string error;
    ASSERT_TRUE(plugin_->attach(rig_, &error)) << error;
    ASSERT_EQ(rig_.windowFrontEnds().size(), 1u);
    panel_ = dynamic_cast<PanelFrontEnd*>(rig_.windowFrontEnds()[0].get());
    ASSERT_NE(panel_, nullptr);
    window_ = test::hiddenPanelWindow(&error);
    ASSERT_TRUE(window_) << error;
    ASSERT_TRUE(panel_->open(window_->sdlWindow(), window_->glContext(), &error)) << error;
    rig_.start();
    frames(2);
  }

  void TearDown() override {
    rig_.stop();
    if (panel_) panel_->close();
    window_.reset();
    plugin_->detach();
    fs::remove_all(dir_);
  }

  // One window frame as the live window runs it (without the face).
  void frame() {
    window_->pollEvents([&](const SDL_Event& e) { return panel_->event(e); });
    WindowFrame f;
    window_->drawableSize(f.width, f.height);
    window_->windowSize(f.windowWidth, f.windowHeight);
    f.renderScale = shownScale_;
    f.autoRenderScale = shownAuto_;
    panel_->layout(f);
    if (f.renderScaleAsked != 0.0f) renderScaleAsks_.push_back(f.renderScaleAsked);
    window_->gl().ClearColor(0.2f, 0.2f, 0.2f, 1.0f);
    window_->gl().Clear(GL_COLOR_BUFFER_BIT);
    panel_->draw(f);
    window_->swap();
  }
  void frames(int n) {
    for (int i = 0; i < n; ++i) frame();
  }

  void push(SDL_Event e) { ASSERT_EQ(SDL_PushEvent(&e), 1) << SDL_GetError(); }
  void move(float x, float y) { pointer_.move(x, y); }
  void button(bool down, float x, float y) { pointer_.button(down, x, y); }
  void type(const char* text) { pointer_.type(text); }
  WidgetRect widget(const std::string& id) { return pointer_.widget(id); }
  void click(const std::string& id) { pointer_.click(id); }
  void drag(const std::string& id, float from, float to) { pointer_.drag(id, from, to); }
  // Folds the expression and camera sections: the session and device rows move up.
  void foldUpperSections() {
    click("section:Expression");
    click("section:Camera and capture");
  }
  void search(const char* text) {
    click("search");
    type(text);
    frames(2);
  }

  // Waits (drawing frames) until `ok` holds for the published face.
  bool waitFor(const std::function<bool(const FaceState&)>& ok) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (std::chrono::steady_clock::now() < end) {
      if (ok(rig_.latest())) return true;
      frame();
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return false;
  }

  // `get` through the API, as a UDP script would ask.
  nlohmann::json get() {
    std::promise<std::string> reply;
    rig_.post([&](AuController&) { reply.set_value(*rig_.api().handle(R"({"cmd":"get"})")); });
    return nlohmann::json::parse(reply.get_future().get());
  }

  double target(const char* name) { return rig_.latest().target[*channelByName(name)]; }

  fs::path dir_;
  float shownScale_ = 1.0f;  // what the window would report (WindowFrame::renderScale)
  bool shownAuto_ = false;
  std::vector<float> renderScaleAsks_;  // every WindowFrame::renderScaleAsked the panel set
  CLI::App app_;
  RigRuntime rig_{test::quietRuntimeOptions(), RigProfile::permissive()};
  std::unique_ptr<Plugin> plugin_;
  PanelFrontEnd* panel_ = nullptr;
  std::unique_ptr<render::SdlWindow> window_;
  test::PanelPointer pointer_{window_, panel_, [this] { frame(); }};
};

TEST_F(PanelTest, DraggingTheAu12SliderSetsAu12AsThePanel) {
  search("au12");
  drag("AU12", 0.1f, 0.6f);
  // `get` is posted after the drag's commands, so it sees them all (the
  // published state may still show a step of the drag on a loaded machine).
  const auto g = get();
  const double l = g["target"].value("AU12L", 0.0), r = g["target"].value("AU12R", 0.0);
  EXPECT_NEAR(l, 3.0, 0.5);  // 60% along 0-5
  EXPECT_DOUBLE_EQ(l, r);    // linked
  EXPECT_DOUBLE_EQ(g["target"].value("AU1L", 0.0), 0.0);
  const ChannelId au12l = *channelByName("AU12L");
  rig_.stop();
  EXPECT_EQ(rig_.sourceName(rig_.controllerForSetup().owner(au12l)), "panel");
}

TEST_F(PanelTest, SplitSlidersMoveOneSide) {
  search("au12");
  click("AU12:split");
  drag("AU12L", 0.0f, 0.9f);
  ASSERT_TRUE(waitFor([](const FaceState& f) { return f.target[*channelByName("AU12L")] > 4.0; }));
  EXPECT_DOUBLE_EQ(target("AU12R"), 0.0);
}

TEST_F(PanelTest, APresetButtonAppliesThePreset) {
  search("no such au");  // the AU list folds away, the presets move up
  click("preset:surprise");
  const auto want = presetValues(*findPreset("surprise"));
  ASSERT_TRUE(waitFor([&](const FaceState& f) { return f.target[want.front().channel] == want.front().value; }));
  for (const AuValue& v : want) EXPECT_DOUBLE_EQ(target(channel(v.channel).name.c_str()), v.value) << channel(v.channel).name;
  EXPECT_DOUBLE_EQ(target("AU12L"), 0.0);
}

TEST_F(PanelTest, IdleTogglesAndResetGoThroughTheApi) {
  search("no such au");
  const bool before = rig_.latest().idleEnabled[0];  // blink
  click("idle:blink");
  ASSERT_TRUE(waitFor([&](const FaceState& f) { return f.idleEnabled[0] != before; }));
  EXPECT_EQ(get()["idle"]["blink"].get<bool>(), !before);
  click("preset:happiness");
  ASSERT_TRUE(waitFor([](const FaceState& f) { return f.target[*channelByName("AU12L")] == 5.0; }));
  click("reset");
  ASSERT_TRUE(waitFor([](const FaceState& f) { return f.target[*channelByName("AU12L")] == 0.0; }));
}

fs::path csvIn(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".csv") return e.path();
  return {};
}

TEST_F(PanelTest, RecordAndStopWritesATimelineThatReplaysToTheSameTargets) {
  search("au12");
  click("record");
  ASSERT_TRUE(waitFor([&](const FaceState&) { return !csvIn(dir_).empty(); }));
  const fs::path file = csvIn(dir_);
  drag("AU12", 0.1f, 0.7f);
  ASSERT_TRUE(waitFor([](const FaceState& f) { return f.target[*channelByName("AU12L")] > 0.0; }));
  click("search:clear");
  search("zz");
  click("preset:sadness");
  ASSERT_TRUE(waitFor([](const FaceState& f) { return f.target[*channelByName("AU15L")] == 5.0; }));
  const std::vector<double> final = rig_.latest().target;
  click("record");  // now "stop"
  // The stop is posted: wait for the file to be closed (its blank end row).
  std::variant<Performance, std::string> loaded;
  ASSERT_TRUE(waitFor([&](const FaceState&) {
    loaded = loadPerformance(file.string(), PerformanceKind::Timeline);
    auto* p = std::get_if<Performance>(&loaded);
    return p && p->warnings.empty() && p->timeline.rows.size() >= 3 && p->timeline.rows.back().values.empty();
  })) << (std::holds_alternative<std::string>(loaded) ? std::get<std::string>(loaded) : "no end row");
  AuController replay(ControllerConfig{});
  replay.idle().setAllEnabled(false);
  TimelinePlayer player(std::get<Performance>(loaded).timeline, replay.config().tickHz);
  while (!player.finished(replay.tickCount())) {
    player.step(replay);
    replay.tick();
  }
  const FaceState s = replay.snapshot();
  for (const Channel& c : channels()) EXPECT_NEAR(s.target[c.id], final[c.id], 1e-3) << c.name;
}

// The camera section's detail buttons ask the window for a render scale,
// once per click (the window's side: WindowCli.DrawsTheFaceAtAShareOfItsPixelsWhenAsked
// and RenderScale.*); the one in use asks nothing again.
TEST_F(PanelTest, TheDetailButtonsAskTheWindowForARenderScaleOnce) {
  click("section:Action Units");  // the camera section moves up into view
  click("section:Expression");
  click("detail:50 %");
  frames(3);
  EXPECT_EQ(renderScaleAsks_, std::vector<float>{0.5f});
  shownScale_ = 0.5f;
  click("detail:auto");
  frames(3);
  EXPECT_EQ(renderScaleAsks_, (std::vector<float>{0.5f, -1.0f}));
  shownAuto_ = true;
  shownScale_ = 0.65f;
  click("detail:auto");  // in use: asks nothing (it would restart auto)
  frames(3);
  EXPECT_EQ(renderScaleAsks_, (std::vector<float>{0.5f, -1.0f}));
  click("detail:75 %");
  click("detail:full");
  frames(3);
  EXPECT_EQ(renderScaleAsks_, (std::vector<float>{0.5f, -1.0f, 0.75f, 1.0f}));
}

TEST_F(PanelTest, F1HidesThePanelAndGivesTheFaceTheWindow) {
  WindowFrame f;
  window_->drawableSize(f.width, f.height);
  window_->windowSize(f.windowWidth, f.windowHeight);
  panel_->layout(f);
  EXPECT_GT(f.faceLeft, 0);
  SDL_Event e{};
  e.type = SDL_KEYDOWN;
  e.key.keysym.sym = SDLK_F1;
  e.key.keysym.scancode = SDL_SCANCODE_F1;
  push(e);
  frame();
  EXPECT_FALSE(panel_->shown());
  WindowFrame g = f;
  g.faceLeft = 0;
  panel_->layout(g);
  EXPECT_EQ(g.faceLeft, 0);
}


void writeFile(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

const char* kTimeline = "time,AU12L,AU12R\n0,0,0\n0.2,4,4\n";

// The browser lists sub-directories first, then timelines; clicking a
// directory enters it, "up" leaves it, clicking a CSV opens and plays it.
TEST_F(PanelTest, TheFileBrowserOpensATimelineByClicking) {
  fs::create_directories(dir_ / "takes");
  writeFile(dir_ / "takes" / "smile.csv", kTimeline);
  writeFile(dir_ / "notes.txt", "not a timeline");
  search("zz");
  foldUpperSections();
  click("browse:open");
  ASSERT_TRUE(panel_->view().browser().active());
  const FileListing& l = panel_->view().browser().listing();
  EXPECT_EQ(fs::path(l.directory), fs::absolute(dir_).lexically_normal());
  ASSERT_EQ(l.entries.size(), 1u);  // takes/ (notes.txt is filtered out)
  EXPECT_TRUE(l.entries[0].directory);
  click("browser:entry:takes");
  EXPECT_EQ(fs::path(panel_->view().browser().listing().directory).filename(), "takes");
  click("browser:up");
  EXPECT_EQ(fs::path(panel_->view().browser().listing().directory), fs::absolute(dir_).lexically_normal());
  click("browser:entry:takes");
  click("browser:entry:smile.csv");
  EXPECT_FALSE(panel_->view().browser().active());
  ASSERT_TRUE(waitFor([](const FaceState& f) { return f.target[*channelByName("AU12L")] == 4.0; }));
  EXPECT_EQ(panel_->view().browser().listing().entries.size(), 1u);  // smile.csv
}

// A directory that vanished between listing and click is a message in the
// panel; the last listing stays and nothing crashes.
TEST_F(PanelTest, TheFileBrowserShowsAnUnreadableDirectoryAsAMessage) {
  fs::create_directories(dir_ / "gone");
  search("zz");
  foldUpperSections();
  click("browse:open");
  ASSERT_EQ(panel_->view().browser().listing().entries.size(), 1u);
  fs::remove_all(dir_ / "gone");
  click("browser:entry:gone");
  const FileListing& l = panel_->view().browser().listing();
  EXPECT_NE(l.error.find("gone"), std::string::npos) << l.error;
  EXPECT_EQ(fs::path(l.directory), fs::absolute(dir_).lexically_normal());
  EXPECT_TRUE(panel_->view().browser().active());
  click("browser:cancel");
  EXPECT_FALSE(panel_->view().browser().active());
}

// "record here" picks the directory a new recording goes to.
TEST_F(PanelTest, TheFileBrowserChoosesWhereARecordingGoes) {
  fs::create_directories(dir_ / "session1");
  search("zz");
  foldUpperSections();
  click("browse:record");
  click("browser:entry:session1");
  click("browser:here");
  EXPECT_FALSE(panel_->view().browser().active());
  click("record");
  ASSERT_TRUE(waitFor([&](const FaceState&) { return !csvIn(dir_ / "session1").empty(); }));
  click("record");  // stop
  EXPECT_TRUE(csvIn(dir_).empty());
}

// The Devices section lists what the devices plug-in publishes: each bound
// control with its live input (the devices side is tested in tests/app).
TEST_F(PanelTest, TheDevicesSectionListsEachBoundControl) {
  search("zz");
  DeviceReadings r;
  DeviceReading& d = r.devices.emplace_back();
  d.key = "gamepad:test";
  d.name = "Test pad";
  d.mapping = "alfred";
  d.bank = "brows";
  d.mode = "direct";
  d.controls.push_back({"lefty", "binding", -0.8, 0.7, true, "AU1L AU1R"});
  d.controls.push_back({"a", "action", 0.0, 0.0, false, "preset happiness"});
  rig_.deviceReadings().publish(r);
  EXPECT_TRUE(rig_.deviceReadings().watched());  // the panel asked for readings
  foldUpperSections();  // and the session: Devices comes into view
  click("section:Record and play");
  frames(2);
  widget("device:0");
  widget("device:0:lefty");
  widget("device:0:a");
}

// The Head (identity) section starts folded and opens alone: it does not
// share its open state with the AU list's "Head" group (AU51-58).
TEST_F(PanelTest, TheHeadSectionOpensWithoutFoldingTheHeadAus) {
  search("au51");
  EXPECT_TRUE(panel_->view().widgets().find("AU51"));
  EXPECT_FALSE(panel_->view().widgets().find("skin"));
  click("section:Head");
  EXPECT_TRUE(panel_->view().widgets().find("skin"));
  EXPECT_TRUE(panel_->view().widgets().find("AU51"));
}

TEST(FileListing, ListsDirectoriesThenTimelinesBoundedAndNamesErrors) {
  const fs::path dir = fs::temp_directory_path() / ("facsrig-listing-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "b-dir");
  writeFile(dir / "z.csv", "time\n");
  writeFile(dir / "a.JSON", "{}");
  writeFile(dir / "c.txt", "");
  fs::create_symlink(dir / "nowhere", dir / "broken.csv");
  FileListing l = listDirectory(dir.string(), {".csv", ".json"});
  EXPECT_TRUE(l.error.empty()) << l.error;
  std::vector<std::string> names;
  for (const auto& e : l.entries) names.push_back(e.name);
  EXPECT_EQ(names, (std::vector<std::string>{"b-dir", "a.JSON", "broken.csv", "z.csv"}));
  EXPECT_FALSE(l.truncated);
  EXPECT_EQ(listDirectory(dir.string(), {}).entries.size(), 5u);
  const FileListing cut = listDirectory(dir.string(), {}, 2);
  EXPECT_TRUE(cut.truncated);
  EXPECT_LE(cut.entries.size(), 2u);
  const FileListing missing = listDirectory((dir / "missing").string(), {});
  EXPECT_NE(missing.error.find("missing"), std::string::npos) << missing.error;
  EXPECT_TRUE(missing.entries.empty());
  const FileListing notDir = listDirectory((dir / "z.csv").string(), {});
  EXPECT_FALSE(notDir.error.empty());
  fs::remove_all(dir);
}

// The face beside the panel: the framed centre lands in the middle of the
// free region, and a 90 degree orbit looks from the side at the same distance.
TEST(PanelCamera, FramesTheFaceInTheFreeRegionAndOrbitsAroundIt) {
  model::Bounds b;
  b.add({-1, -1, -1});
  b.add({1, 1, 1});
  const render::Camera framed = render::frameBounds(b, render::CameraView::Front, 800.0f / 720.0f);
  const render::Camera placed = render::placeInRegion(framed, 480, 800, 1280);
  const glm::vec4 clip = placed.projection * placed.view * glm::vec4(b.center(), 1.0f);
  const float ndcX = clip.x / clip.w;
  EXPECT_NEAR((ndcX + 1.0f) * 0.5f * 1280.0f, 480.0f + 400.0f, 1.0f);
  const render::Camera side = render::orbitCamera(framed, b.center(), 90.0f, 0.0f, 1.0f);
  EXPECT_NEAR(glm::length(side.position - b.center()), glm::length(framed.position - b.center()), 1e-3);
  EXPECT_NEAR(std::abs(side.forward.x), 1.0f, 0.01f);
  const render::Camera near = render::orbitCamera(framed, b.center(), 0.0f, 0.0f, 2.0f);
  EXPECT_NEAR(glm::length(near.position - b.center()) * 2.0f, glm::length(framed.position - b.center()), 1e-3);
}

}  // namespace
}  // namespace facsrig
