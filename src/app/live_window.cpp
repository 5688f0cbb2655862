#include "app/live_window.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <optional>

#include "render/camera_orbit.hpp"
#include "core/log.hpp"
#include "render/pose_binding.hpp"
#include "render/renderer.hpp"
#include "runtime/rig_runtime.hpp"
#include "render/sdl_window.hpp"
#include "app/render_scale_governor.hpp"
#include "app/window_overlay.hpp"

namespace facsrig::app {

namespace {

// OpenFACS's hotkeys: 1 all idle off, 2 all on, 3-6 toggle one behaviour.
void postHotkey(runtime::RigRuntime& rig, char key) {
  auto toggle = [&](core::IdleBehaviour b) {
    rig.post([b](core::AuController& c) { c.idle().setEnabled(b, !c.idle().enabled(b)); });
  };
  switch (key) {
    case '1':
    case '2':
      rig.post([on = key == '2'](core::AuController& c) {
        c.idle().setAllEnabled(on);
      });
      break;
    case '3': toggle(core::IdleBehaviour::Blink); break;
    case '4': toggle(core::IdleBehaviour::Neck); break;
    case '5': toggle(core::IdleBehaviour::Mouth); break;
    case '6': toggle(core::IdleBehaviour::Eyelids); break;
    default: break;
  }
}

void writeScreenshot(render::Renderer& renderer, int w, int h, const std::string& path) {
  image::Image shot;
  shot.width = w;
  shot.height = h;
  renderer.readPixels(0, w, h, shot.rgba);
  std::string err;
  if (writePng(shot, path, &err)) core::logInfo("window: screenshot " + path);
  else core::logError("window: " + err);
}

// The face's camera for this frame: the front ends' view, orbit and zoom,
// framed into the part of the window they leave free.
render::Camera faceCamera(const model::Bounds& bounds, const runtime::WindowFrame& f) {
  const int faceWidth = std::max(1, f.width - f.faceLeft);
  const auto view = render::cameraViewByName(f.cameraView).value_or(render::CameraView::Front);
  render::Camera c = render::frameBounds(bounds, view, float(faceWidth) / float(f.height));
  if (f.orbitYaw != 0.0f || f.orbitPitch != 0.0f || f.zoom != 1.0f)
    c = render::orbitCamera(c, bounds.center(), f.orbitYaw, f.orbitPitch, f.zoom);
  return render::placeInRegion(c, f.faceLeft, faceWidth, f.width);
}

// The window's frame rate and the simulation's tick rate over the run: the
// figure that shows a front end (the panel) neither slows the window nor stalls ticks.
void logRate(std::uint64_t frames, std::uint64_t ticks, double seconds) {
  char line[160];
  std::snprintf(line, sizeof line, "window: %llu frames in %.1f s (%.1f fps), %llu ticks (%.1f per s)",
                static_cast<unsigned long long>(frames), seconds, seconds > 0 ? frames / seconds : 0.0,
                static_cast<unsigned long long>(ticks), seconds > 0 ? ticks / seconds : 0.0);
  core::logInfo(line);
}

// Opens the plug-ins' front ends (the panel); one that cannot open is left out.
std::vector<runtime::WindowFrontEnd*> openFrontEnds(runtime::RigRuntime& rig, render::SdlWindow& window) {
  std::vector<runtime::WindowFrontEnd*> open;
  for (const auto& f : rig.windowFrontEnds()) {
    std::string err;
    if (f->open(window.sdlWindow(), window.glContext(), &err)) open.push_back(f.get());
    else core::logError("window: " + err);
  }
  return open;
}

// Frames per second over half-second windows, for the overlay and the panel.
class FpsMeter {
 public:
  using Clock = std::chrono::steady_clock;
  void frame() {
    ++frames_;
    const double since = std::chrono::duration<double>(Clock::now() - start_).count();
    if (since >= 0.5) {
      fps_ = frames_ / since;
      frames_ = 0;
      start_ = Clock::now();
    }
  }
  double fps() const { return fps_; }

 private:
  Clock::time_point start_ = Clock::now();
  int frames_ = 0;
  double fps_ = 0.0;
};

// The window's loop on the main thread: input, the latest face, the front
// ends, the overlay, then swap (vsync paces it).
class LiveWindow {
 public:
  using Clock = std::chrono::steady_clock;
  LiveWindow(runtime::RigRuntime& rig, const WindowSettings& s, const sigset_t& signals)
      : rig_(rig), s_(s), signals_(signals), binding_(*s.model, rig.profile()) {}

  bool open(std::string* error) {
    render::SdlWindow::Options wo;
    wo.title = "facsrig - " + rig_.profile().source();
    wo.width = s_.width;
    wo.height = s_.height;
    window_ = render::SdlWindow::create(wo, error);
    if (!window_) return false;
    auto created = render::Renderer::create(window_->gl(), *s_.model);
    if (auto* e = std::get_if<std::string>(&created)) {
      *error = *e;
      return false;
    }
    renderer_ = std::move(std::get<std::unique_ptr<render::Renderer>>(created));
    setRenderScale(s_.renderScale);
    core::logInfo("window: " + window_->version() + "; H shows the overlay, F11 fullscreen, Esc quits");
    bounds_ = s_.model->framingBounds();  // the first identity's: the camera stays put when it changes
    pose_ = render::restPose(*s_.model);
    overlay_ = s_.overlay;
    frontEnds_ = openFrontEnds(rig_, *window_);
    return true;
  }

  bool run(std::string* error) {
    const auto start = Clock::now();
    std::uint64_t frames = 0;
    const std::uint64_t firstTick = rig_.latest().tick;
    bool quit = false;
    bool ok = true;
    while (!quit && ok) {
      quit = handleInput() || stopAsked(start);
      bool drawn = false;
      ok = drawFrame(quit, drawn, error);
      if (drawn) ++frames;
    }
    if (ok) logRate(frames, rig_.latest().tick - firstTick, std::chrono::duration<double>(Clock::now() - start).count());
    for (auto* f : frontEnds_) f->close();
    renderer_.reset();
    return ok;
  }

 private:
  // Window events (front ends first: they may consume them); true to quit.
  bool handleInput() {
    auto consume = [&](const SDL_Event& e) {
      bool used = false;
      for (auto* f : frontEnds_) used = f->event(e) || used;
      return used;
    };
    bool quit = false;
    for (const auto& e : window_->pollEvents(consume)) {
      if (e.type == render::WindowEvent::Type::Quit || e.key == "Escape") quit = true;
      else if (e.key == "F11" || e.key == "Alt+Return") window_->toggleFullscreen();
      else if (e.key == "h" || e.key == "H") overlay_ = !overlay_;
      else if (e.key.size() == 1) postHotkey(rig_, e.key[0]);
    }
    return quit;
  }

  // A stop signal, the duration, or the caller's condition (a timeline ended).
  bool stopAsked(Clock::time_point start) const {
    timespec zero{0, 0};
    if (sigtimedwait(&signals_, nullptr, &zero) > 0) return true;
    if (s_.duration > 0.0 && std::chrono::duration<double>(Clock::now() - start).count() >= s_.duration) return true;
    return s_.done && s_.done();
  }

  // One frame; `drawn` is false when the window has no area (minimised).
  bool drawFrame(bool last, bool& drawn, std::string* error) {
    const Clock::time_point begun = Clock::now();
    const core::FaceState state = rig_.latest();
    rig_.profile().evaluate(state, rigPose_);
    binding_.apply(rigPose_, pose_);
    // A new identity is baked here, between frames, never in the tick loop.
    if (s_.appearance && s_.appearance->update(*s_.model)) renderer_->restChanged();
    renderer_->setPose(pose_);
    runtime::WindowFrame frame;
    window_->drawableSize(frame.width, frame.height);
    window_->windowSize(frame.windowWidth, frame.windowHeight);
    frame.fps = fps_.fps();
    if (frame.width <= 0 || frame.height <= 0) return true;
    for (auto* f : frontEnds_) f->layout(frame);
    if (frame.renderScaleAsked != 0.0f) setRenderScale(frame.renderScaleAsked);
    // For the front ends' draw(), once what they asked is in force.
    frame.renderScale = renderer_->renderScale();
    frame.autoRenderScale = governor_.has_value();
    frame.faceLeft = std::clamp(frame.faceLeft, 0, frame.width - 1);
    const int w = frame.width, h = frame.height;
    std::string drawError;
    if (!renderer_->draw(faceCamera(bounds_, frame), w, h, 0, aa_, &drawError)) {
      *error = "window: " + drawError;
      return false;
    }
    if (overlay_) {
      const image::Image o =
          drawOverlay(state, {fps_.fps(), renderer_->renderScale(), rig_.status()}, h >= 1400 ? 3 : h >= 800 ? 2 : 1);
      renderer_->drawOverlay(o.rgba.data(), o.width, o.height, frame.faceLeft + 8, 8, w, h, 0);
    }
    for (auto* f : frontEnds_) f->draw(frame);
    if (!frame.screenshot.empty()) writeScreenshot(*renderer_, w, h, frame.screenshot);
    if (last && !s_.screenshot.empty()) writeScreenshot(*renderer_, w, h, s_.screenshot);
    if (governor_) adjustRenderScale(begun);
    window_->swap();  // vsync paces the loop
    fps_.frame();
    drawn = true;
    return true;
  }

  // A share of the pixels (0.25-1), or negative for auto (a governor that
  // starts at full size and aims at 60 fps, or at a slower display's rate).
  void setRenderScale(float asked) {
    if (asked < 0.0f) {
      const int hz = window_->refreshRate();
      governor_.emplace(hz > 0 && hz < 60 ? double(hz) : 60.0);
      lastBegun_.reset();
      asked = governor_->scale();
    } else {
      governor_.reset();
    }
    renderer_->setRenderScale(asked);
  }

  // --render-scale auto: the frame's work is timed to the end of its
  // drawing (glFinish: on llvmpipe the swap would wait for it anyway), the
  // period from the start of the frame before.
  void adjustRenderScale(Clock::time_point begun) {
    renderer_->finish();
    const double work = std::chrono::duration<double>(Clock::now() - begun).count();
    const double period = lastBegun_ ? std::chrono::duration<double>(begun - *lastBegun_).count() : work;
    lastBegun_ = begun;
    // Only a change is passed on: a renderer that fell back to every pixel
    // (no framebuffer for the smaller frame) is not asked again each frame.
    const float before = governor_->scale();
    if (const float s = governor_->frame(period, work); s != before) {
      renderer_->setRenderScale(s);
      // Said, so that a puppeteer's log shows why the face went soft or sharp.
      char line[64];
      std::snprintf(line, sizeof line, "window: auto render scale %.0f %% -> %.0f %%", double(before) * 100.0,
                    double(s) * 100.0);
      core::logInfo(line);
    }
  }

  runtime::RigRuntime& rig_;
  const WindowSettings& s_;
  const sigset_t& signals_;
  const render::PoseBinding binding_;
  const render::Antialiasing aa_ = render::antialiasingByName(s_.antialiasing).value_or(render::Antialiasing::Fxaa);
  std::unique_ptr<render::SdlWindow> window_;
  std::unique_ptr<render::Renderer> renderer_;
  model::Bounds bounds_;
  core::RigPose rigPose_;
  render::ModelPose pose_;
  bool overlay_ = false;
  FpsMeter fps_;
  std::optional<RenderScaleGovernor> governor_;
  std::optional<Clock::time_point> lastBegun_;
  std::vector<runtime::WindowFrontEnd*> frontEnds_;
};

}  // namespace

bool runLiveWindow(runtime::RigRuntime& rig, const WindowSettings& s, const sigset_t& signals, std::string* error) {
  LiveWindow window(rig, s, signals);
  return window.open(error) && window.run(error);
}

}  // namespace facsrig::app
