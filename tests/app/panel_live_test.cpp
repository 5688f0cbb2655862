// The control panel in the whole rig, as `facsrig --panel` runs it: every
// plug-in from the table, the bundled ICT head rendered in a real window
// (SDL's offscreen driver, llvmpipe) with the app's appearance commands, and
// synthetic SDL mouse events on the panel. Checks what the clicks do to the
// engine, to the model the window holds and to the rendered pixels; and that
// a device's live control values reach the panel.
#include <CLI/CLI.hpp>
#include <SDL.h>
#include <gtest/gtest.h>

#include "image/image.hpp"
#include "support/test_framebuffer.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <thread>

#include "app/appearance_options.hpp"
#include "core/au_catalog.hpp"
#include "render/camera_orbit.hpp"
#include "plugins/panel/panel_front_end.hpp"
#include "plugins/panel/panel_pointer.hpp"
#include "runtime/plugin.hpp"
#include "render/pose_binding.hpp"
#include "app/render_setup.hpp"
#include "render/renderer.hpp"
#include "runtime/rig_runtime.hpp"
#include "support/plugin_rig.hpp"
#include "render/sdl_window.hpp"

namespace facsrig {
using namespace facsrig::app;
using namespace facsrig::core;
using namespace facsrig::render;
using namespace facsrig::plugins::panel;
using namespace facsrig::runtime;
namespace {

namespace fs = std::filesystem;

// The mean of R+G+B over a box in the middle of the face's part of the window
// (cheeks, nose, mouth: skin), and the pixels of that part.
struct FacePixels {
  std::vector<std::uint8_t> rgba;
  int width = 0, height = 0, faceLeft = 0;
  double meanSkin() const {
    const int fw = width - faceLeft;
    double sum = 0;
    int n = 0;
    for (int y = height * 2 / 5; y < height * 3 / 5; ++y)
      for (int x = faceLeft + fw * 2 / 5; x < faceLeft + fw * 3 / 5; ++x, ++n) {
        const std::uint8_t* p = &rgba[(std::size_t(y) * width + x) * 4];
        sum += p[0] + p[1] + p[2];
      }
    return n ? sum / n : 0.0;
  }
  // Pixels of the face's part that differ by more than `tolerance` in any channel.
  int differing(const FacePixels& o, int tolerance = 8) const {
    int n = 0;
    for (int y = 0; y < height; ++y)
      for (int x = faceLeft; x < width; ++x)
        for (int c = 0; c < 3; ++c) {
          const std::size_t i = (std::size_t(y) * width + x) * 4 + c;
          if (std::abs(int(rgba[i]) - int(o.rgba[i])) > tolerance) {
            ++n;
            break;
          }
        }
    return n;
  }
};

class PanelLiveTest : public ::testing::Test {
 protected:
  void TearDown() override {
    if (rig_) rig_->stop();
    if (panel_) panel_->close();
    renderer_.reset();
    window_.reset();
    for (auto& p : plugins_) p->detach();
    fs::remove_all(dir_);
  }

  // Starts the rig with these extra options (after `facsrig --panel --panel-dir DIR`).
  void start(std::vector<std::string> extra, bool withFace) {
    dir_ = fs::temp_directory_path() / ("facsrig-panel-live-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    auto loaded = loadCharacter(defaultModelPath(), "");
    ASSERT_TRUE(std::holds_alternative<LoadedCharacter>(loaded)) << std::get<std::string>(loaded);
    character_ = std::move(std::get<LoadedCharacter>(loaded));
    rig_ = std::make_unique<RigRuntime>(test::quietRuntimeOptions(), character_->profile);
    plugins_ = makePlugins();
    for (auto& p : plugins_) p->addOptions(app_);
    std::vector<std::string> args = {"facsrig", "--panel", "--panel-dir", dir_.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    std::vector<const char*> argv;
    for (const auto& a : args) argv.push_back(a.c_str());
    app_.parse(int(argv.size()), argv.data());
    if (withFace) {
      AppearanceOptions none;  // loads identity.bin, changes nothing
      ASSERT_FALSE(none.apply(character_->model, "", appearance_));
      addAppearanceCommands(rig_->api(), appearance_);
    }
    std::string error;
    for (auto& p : plugins_) ASSERT_TRUE(p->attach(*rig_, &error)) << error;
    for (const auto& f : rig_->windowFrontEnds())
      if (auto* p = dynamic_cast<PanelFrontEnd*>(f.get())) panel_ = p;
    ASSERT_NE(panel_, nullptr);
    window_ = test::hiddenPanelWindow(&error);
    ASSERT_TRUE(window_) << error;
    if (withFace) {
      auto r = render::Renderer::create(window_->gl(), character_->model);
      ASSERT_TRUE(std::holds_alternative<std::unique_ptr<render::Renderer>>(r)) << std::get<std::string>(r);
      renderer_ = std::move(std::get<std::unique_ptr<render::Renderer>>(r));
      binding_.emplace(character_->model, rig_->profile());
      pose_ = render::restPose(character_->model);
    }
    ASSERT_TRUE(panel_->open(window_->sdlWindow(), window_->glContext(), &error)) << error;
    rig_->start();
    frames(2);
  }

  // One frame as the live window draws it: the face (when there is one) in
  // the part the panel leaves free, then the panel.
  void frame(FacePixels* capture = nullptr) {
    window_->pollEvents([&](const SDL_Event& e) { return panel_->event(e); });
    WindowFrame f;
    window_->drawableSize(f.width, f.height);
    window_->windowSize(f.windowWidth, f.windowHeight);
    panel_->layout(f);
    if (renderer_) {
      rig_->profile().evaluate(rig_->latest(), rigPose_);
      binding_->apply(rigPose_, pose_);
      if (appearance_.update(character_->model)) renderer_->restChanged();
      renderer_->setPose(pose_);
      const int faceWidth = f.width - f.faceLeft;
      model::Bounds framed = character_->model.framingBounds();
      framed.min += framingShift_;
      framed.max += framingShift_;
      render::Camera c = render::frameBounds(framed, render::CameraView::Front, float(faceWidth) / float(f.height));
      if (zoom_ != 1.0f) c = render::orbitCamera(c, 0.5f * (framed.min + framed.max), 35.0f, 10.0f, zoom_);
      std::string error;
      camera_ = render::placeInRegion(c, f.faceLeft, faceWidth, f.width);
      ASSERT_TRUE(renderer_->draw(camera_, f.width, f.height, 0, aa_, &error)) << error;
    } else {
      window_->gl().ClearColor(0.2f, 0.2f, 0.2f, 1.0f);
      window_->gl().Clear(GL_COLOR_BUFFER_BIT);
    }
    if (capture) {  // before the panel: only the face
      capture->width = f.width;
      capture->height = f.height;
      capture->faceLeft = f.faceLeft;
      renderer_->readPixels(0, f.width, f.height, capture->rgba);
    }
    panel_->draw(f);
    window_->swap();
  }
  void frames(int n) {
    for (int i = 0; i < n; ++i) frame();
  }
  FacePixels shot() {
    FacePixels p;
    frame(&p);
    return p;
  }

  WidgetRect widget(const std::string& id) { return pointer_.widget(id); }
  void click(const std::string& id) { pointer_.click(id); }
  void drag(const std::string& id, float from, float to) { pointer_.drag(id, from, to); }
  // Draws frames until `ok` holds (or 20 s).
  bool waitFor(const std::function<bool()>& ok) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (std::chrono::steady_clock::now() < end) {
      if (ok()) return true;
      frame();
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return false;
  }
  const model::Material* material(const std::string& name) const {
    for (const auto& m : character_->model.materials)
      if (m.name == name) return &m;
    return nullptr;
  }
  // Every mesh's rest positions (the identity is baked into them).
  std::vector<glm::vec3> restPositions() const {
    std::vector<glm::vec3> all;
    for (const auto& m : character_->model.meshes)
      for (const auto& s : m.streams) all.insert(all.end(), s.positions.begin(), s.positions.end());
    return all;
  }
  // Only the head's sections open: the AU list, expression and session fold away.
  void showHead() {
    for (const char* s : {"section:Action Units", "section:Expression", "section:Record and play", "section:Head"}) click(s);
  }

  fs::path dir_;
  CLI::App app_;
  std::optional<LoadedCharacter> character_;
  render::AppearanceRuntime appearance_;
  std::unique_ptr<RigRuntime> rig_;
  std::vector<std::unique_ptr<Plugin>> plugins_;
  PanelFrontEnd* panel_ = nullptr;
  std::unique_ptr<render::SdlWindow> window_;
  test::PanelPointer pointer_{window_, panel_, [this] { frame(); }};
  std::unique_ptr<render::Renderer> renderer_;
  render::Antialiasing aa_ = render::Antialiasing::None;  // the face's, in frame()
  render::Camera camera_;                                  // the face's in the last frame()
  glm::vec3 framingShift_{0.0f};                           // frame() aims this far off the character
  float zoom_ = 1.0f;                                      // and turned and this much closer
  std::optional<render::PoseBinding> binding_;
  RigPose rigPose_;
  render::ModelPose pose_;
};

// Pixels whose colour differs (the window has no alpha) between what the
// window showed and `camera_`'s frame drawn offscreen by drawImage.
int differFromOffscreen(const render::GlApi& gl, render::Renderer& renderer, const render::Camera& camera,
                        render::Antialiasing aa, const FacePixels& shown) {
  image::Image offscreen;
  {
    const test::TestFramebuffer target(gl, shown.width, shown.height);
    std::string error;
    EXPECT_TRUE(renderer.drawImage(camera, shown.width, shown.height, target.id(), aa, offscreen, &error)) << error;
  }
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  if (offscreen.rgba.size() != shown.rgba.size()) return -1;
  const FacePixels whole{std::move(offscreen.rgba), offscreen.width, offscreen.height, 0};  // the whole frame, not the face's part
  return whole.differing(shown, 0);
}

// What the window shows (drawn in a framebuffer of the renderer's own,
// FXAA in place, copied to the window's) is the frame drawImage gives
// offscreen, read back and filtered in memory, to the byte.
TEST_F(PanelLiveTest, TheWindowShowsTheOffscreenFrame) {
  start({}, true);
  for (auto aa : {render::Antialiasing::None, render::Antialiasing::Fxaa}) {
    SCOPED_TRACE(int(aa));
    aa_ = aa;
    const FacePixels shown = shot();  // read from the window before the panel draws
    EXPECT_EQ(differFromOffscreen(window_->gl(), *renderer_, camera_, aa, shown), 0)
        << "of " << shown.width << "x" << shown.height;
  }
}

// Drawn at a share of its pixels (--render-scale, the panel's detail
// buttons), the window shows to the byte what the renderer scales up into a
// framebuffer of its own at the same scale (RenderScale.* hold that one to
// the smaller frame scaled up on the CPU): the window's other pixel format
// and size change nothing in the copy.
TEST_F(PanelLiveTest, TheWindowShowsTheScaledFrameAsAFramebufferOfItsOwnGetsIt) {
  start({}, true);
  rig_->stop();  // the face holds still between the two draws
  for (float scale : {0.5f, 0.75f, 0.63f}) {
    SCOPED_TRACE(scale);
    renderer_->setRenderScale(scale);
    aa_ = render::Antialiasing::Fxaa;
    const FacePixels shown = shot();
    image::Image own;
    {
      const test::TestFramebuffer target(window_->gl(), shown.width, shown.height);
      std::string error;
      ASSERT_TRUE(renderer_->draw(camera_, shown.width, shown.height, target.id(), aa_, &error)) << error;
      own.width = shown.width, own.height = shown.height;
      renderer_->readPixels(target.id(), own.width, own.height, own.rgba);
    }
    window_->gl().BindFramebuffer(GL_FRAMEBUFFER, 0);
    ASSERT_EQ(own.rgba.size(), shown.rgba.size());
    const FacePixels whole{std::move(own.rgba), own.width, own.height, 0};
    EXPECT_EQ(whole.differing(shown, 0), 0) << "of " << shown.width << "x" << shown.height;
  }
  renderer_->setRenderScale(1.0f);
}

// The same with the character cut by the frame's edges (turned and close),
// with nothing in view (the camera aimed beside it: the filter's rectangle
// is empty), and for a frame that repeats the one before (what was culled
// and filtered for it is reused). The rig is stopped so the face holds still.
TEST_F(PanelLiveTest, TheWindowShowsTheOffscreenFrameCutEmptyOrRepeated) {
  start({}, true);
  rig_->stop();
  const glm::vec3 size = character_->model.framingBounds().max - character_->model.framingBounds().min;
  struct View {
    const char* what;
    glm::vec3 shift;
    float zoom;
  };
  for (const View& v : {View{"cut by the edges", glm::vec3(0.0f), 2.0f}, View{"nothing in view", glm::vec3(4.0f * size.x, 0, 0), 1.0f}})
    for (auto aa : {render::Antialiasing::None, render::Antialiasing::Fxaa}) {
      SCOPED_TRACE(testing::Message() << v.what << ", aa " << int(aa));
      aa_ = aa;
      framingShift_ = v.shift;
      zoom_ = v.zoom;
      const FacePixels first = shot();
      // Skin-coloured pixels (red well above blue; the backdrop is grey) on
      // the face region's border, and in all of it.
      int onBorder = 0, inRegion = 0;
      for (int y = 0; y < first.height; ++y)
        for (int x = first.faceLeft; x < first.width; ++x) {
          const std::uint8_t* p = &first.rgba[(std::size_t(y) * first.width + x) * 4];
          const bool skin = p[0] > p[2] + 20;
          inRegion += skin;
          onBorder += skin && (y == 0 || y == first.height - 1 || x == first.width - 1);
        }
      if (v.zoom > 1.0f) EXPECT_GT(onBorder, 50) << "the character should cross the frame's edges";
      else EXPECT_EQ(inRegion, 0) << "nothing should be in view";
      const FacePixels again = shot();  // window frames back to back
      EXPECT_TRUE(again.rgba == first.rgba);
      EXPECT_EQ(differFromOffscreen(window_->gl(), *renderer_, camera_, aa, again), 0);
    }
}

TEST_F(PanelLiveTest, TheSkinPickerDarkensTheSkin) {
  start({}, true);
  ASSERT_TRUE(appearance_.hasIdentities());
  showHead();
  const FacePixels before = shot();
  drag("skin", 0.45f, 1.0f);  // Monk 5 -> 10, sent on release
  const glm::vec3 deep = *render::monkSkinTone(10);
  ASSERT_TRUE(waitFor([&] { return material("skin") && glm::vec3(material("skin")->baseColor) == deep; }));
  EXPECT_EQ(glm::vec3(material("lips")->baseColor), deep);
  EXPECT_TRUE(panel_->view().widgets().find("skin"));
  const FacePixels after = shot();
  // Monk 10 is the deepest swatch: the lit skin loses well over a third of its brightness.
  EXPECT_LT(after.meanSkin(), before.meanSkin() * 0.65) << before.meanSkin() << " -> " << after.meanSkin();
  drag("skin", 0.98f, 0.0f);  // Monk 1, the lightest
  ASSERT_TRUE(waitFor([&] { return glm::vec3(material("skin")->baseColor) == *render::monkSkinTone(1); }));
  const double light = shot().meanSkin();
  EXPECT_GT(light, before.meanSkin() * 1.05);
  std::cout << "mean R+G+B of the face's middle: Monk 5 " << before.meanSkin() << ", Monk 10 " << after.meanSkin()
            << ", Monk 1 " << light << "\n";
}

TEST_F(PanelLiveTest, TheIdentityAndIrisPickersChangeTheFace) {
  start({}, true);
  showHead();
  const std::vector<glm::vec3> generic = restPositions();
  const FacePixels before = shot();
  click("identity:next");  // identity 1: a reproducible random face
  ASSERT_TRUE(waitFor([&] { return restPositions() != generic; }));
  const FacePixels other = shot();
  const int changed = other.differing(before);
  const int facePixels = (before.width - before.faceLeft) * before.height;
  EXPECT_GT(changed, facePixels / 50) << changed << " of " << facePixels << " pixels changed";
  std::cout << "identity 0 -> 1: " << changed << " of " << facePixels << " face-side pixels changed\n";
  // The same identity again is the same face: baked from the index, not from chance.
  std::vector<glm::vec3> first = restPositions();
  click("identity");  // apply (identity 1 again)
  frames(3);
  EXPECT_EQ(restPositions(), first);
  click("eyes:blue");
  const glm::vec3 blue = *render::irisColour("blue");
  ASSERT_TRUE(waitFor([&] { return glm::vec3(material("iris")->baseColor) == blue; }));
}

// A gamepad (played from a device stream, through the devices plug-in and
// the shipped Alfred map) moves its left stick: the panel's Devices section
// shows the device, its mapping and bank, and the stick's live value.
TEST_F(PanelLiveTest, TheDevicesSectionShowsTheLiveValueOfEachBoundControl) {
  const fs::path replay = fs::temp_directory_path() / ("facsrig-panel-pad-" + std::to_string(::getpid()) + ".jsonl");
  std::ofstream(replay) << R"({"t": 0.0, "device": "pad", "add": {"kind": "gamepad", "name": "Xbox 360 Controller", "vid": "045e", "pid": "028e"}})"
                        << "\n"
                        << R"({"t": 0.1, "device": "pad", "control": "lefty", "value": -0.75})" << "\n";
  start({"--no-devices", "--device-replay", replay.string()}, false);
  fs::remove(replay);
  auto stickMoved = [&] {
    const auto r = rig_->deviceReadings().latest();
    if (!r || r->devices.empty()) return false;
    for (const ControlReading& c : r->devices[0].controls)
      if (c.control == "lefty" && c.known && c.input != 0.0) return true;  // the replay has moved it
    return false;
  };
  ASSERT_TRUE(waitFor(stickMoved));
  const auto readings = rig_->deviceReadings().latest();
  const DeviceReading& pad = readings->devices[0];
  EXPECT_EQ(pad.name, "Xbox 360 Controller");
  EXPECT_FALSE(pad.mapping.empty());
  EXPECT_FALSE(pad.bank.empty());
  EXPECT_EQ(pad.mode, "direct");
  const ControlReading* lefty = nullptr;
  for (const ControlReading& c : pad.controls)
    if (c.control == "lefty" && c.drive > 0) lefty = &c;  // the half the stick is pushed to
  ASSERT_NE(lefty, nullptr);
  EXPECT_DOUBLE_EQ(lefty->input, -0.75);
  EXPECT_EQ(lefty->role, "binding");
  EXPECT_NE(lefty->moves.find("AU1"), std::string::npos) << lefty->moves;  // stick up: inner brows up
  // The face moved because of it, and the panel lists the control.
  ASSERT_TRUE(waitFor([&] { return rig_->latest().target[*channelByName("AU1L")] > 0.0; }));
  for (const char* s : {"section:Action Units", "section:Expression", "section:Record and play"}) click(s);
  frames(2);
  widget("device:0");
  widget("device:0:lefty");
}

}  // namespace
}  // namespace facsrig
