#include "live_window.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>

#include "camera_orbit.hpp"
#include "log.hpp"
#include "pose_binding.hpp"
#include "renderer.hpp"
#include "rig_runtime.hpp"
#include "sdl_window.hpp"
#include "window_overlay.hpp"

namespace facsrig {

namespace {

// OpenFACS's hotkeys: 1 all idle off, 2 all on, 3-6 toggle one behaviour.
void postHotkey(RigRuntime& rig, char key) {
  auto toggle = [&](IdleBehaviour b) {
    rig.post([b](AuController& c) { c.idle().setEnabled(b, !c.idle().enabled(b)); });
  };
  switch (key) {
    case '1':
    case '2':
      rig.post([on = key == '2'](AuController& c) {
        c.idle().setAllEnabled(on);
      });
      break;
    case '3': toggle(IdleBehaviour::Blink); break;
    case '4': toggle(IdleBehaviour::Neck); break;
    case '5': toggle(IdleBehaviour::Mouth); break;
    case '6': toggle(IdleBehaviour::Eyelids); break;
    default: break;
  }
}

void writeScreenshot(render::Renderer& renderer, int w, int h, const std::string& path) {
  Image shot;
  shot.width = w;
  shot.height = h;
  renderer.readPixels(0, w, h, shot.rgba);
  std::string err;
  if (writePng(shot, path, &err)) logInfo("window: screenshot " + path);
  else logError("window: " + err);
}

// The face's camera for this frame: the front ends' view, orbit and zoom,
// framed into the part of the window they leave free.
render::Camera faceCamera(const model::Bounds& bounds, const WindowFrame& f) {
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
  logInfo(line);
}

// Opens the plug-ins' front ends (the panel); one that cannot open is left out.
std::vector<WindowFrontEnd*> openFrontEnds(RigRuntime& rig, render::SdlWindow& window) {
  std::vector<WindowFrontEnd*> open;
  for (const auto& f : rig.windowFrontEnds()) {
    std::string err;
    if (f->open(window.sdlWindow(), window.glContext(), &err)) open.push_back(f.get());
    else logError("window: " + err);
  }
  return open;
}

}  // namespace

bool runLiveWindow(RigRuntime& rig, const WindowSettings& s, const sigset_t& signals, std::string* error) {
  auto aa = render::antialiasingByName(s.antialiasing).value_or(render::Antialiasing::Fxaa);
  render::SdlWindow::Options wo;
  wo.title = "facsrig - " + rig.profile().source();
  wo.width = s.width;
  wo.height = s.height;
  auto window = render::SdlWindow::create(wo, error);
  if (!window) return false;
  auto created = render::Renderer::create(window->gl(), *s.model);
  if (auto* e = std::get_if<std::string>(&created)) {
    *error = *e;
    return false;
  }
  auto renderer = std::move(std::get<std::unique_ptr<render::Renderer>>(created));
  const render::PoseBinding binding(*s.model, rig.profile());
  logInfo("window: " + window->version() + "; H shows the overlay, F11 fullscreen, Esc quits");

  const model::Bounds bounds = s.model->framingBounds();
  RigPose rigPose;
  render::ModelPose pose = render::restPose(*s.model);
  bool overlay = s.overlay;
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto fpsStart = start;
  int fpsFrames = 0;
  double fps = 0.0;
  std::vector<WindowFrontEnd*> frontEnds = openFrontEnds(rig, *window);
  std::uint64_t frames = 0;
  const std::uint64_t firstTick = rig.latest().tick;
  bool quit = false;
  while (!quit) {
    auto consume = [&](const SDL_Event& e) {
      bool used = false;
      for (auto* f : frontEnds) used = f->event(e) || used;
      return used;
    };
    for (const auto& e : window->pollEvents(consume)) {
      if (e.type == render::WindowEvent::Type::Quit || e.key == "Escape") quit = true;
      else if (e.key == "F11" || e.key == "Alt+Return") window->toggleFullscreen();
      else if (e.key == "h" || e.key == "H") overlay = !overlay;
      else if (e.key.size() == 1) postHotkey(rig, e.key[0]);
    }
    timespec zero{0, 0};
    if (sigtimedwait(&signals, nullptr, &zero) > 0) quit = true;
    if (s.duration > 0.0 && std::chrono::duration<double>(Clock::now() - start).count() >= s.duration) quit = true;
    if (s.done && s.done()) quit = true;

    const FaceState state = rig.latest();
    rig.profile().evaluate(state, rigPose);
    binding.apply(rigPose, pose);
    // A new identity is baked here, between frames, never in the tick loop.
    if (s.appearance && s.appearance->update(*s.model)) renderer->restChanged();
    renderer->setPose(pose);
    WindowFrame frame;
    window->drawableSize(frame.width, frame.height);
    window->windowSize(frame.windowWidth, frame.windowHeight);
    frame.fps = fps;
    if (frame.width <= 0 || frame.height <= 0) continue;
    for (auto* f : frontEnds) f->layout(frame);
    frame.faceLeft = std::clamp(frame.faceLeft, 0, frame.width - 1);
    const int w = frame.width, h = frame.height;
    std::string drawError;
    if (!renderer->draw(faceCamera(bounds, frame), w, h, 0, aa, &drawError)) {
      *error = "window: " + drawError;
      for (auto* f : frontEnds) f->close();
      return false;
    }
    if (overlay) {
      const Image o = drawOverlay(state, {fps, rig.status()}, h >= 1400 ? 3 : h >= 800 ? 2 : 1);
      renderer->drawOverlay(o.rgba.data(), o.width, o.height, frame.faceLeft + 8, 8, w, h, 0);
    }
    for (auto* f : frontEnds) f->draw(frame);
    if (!frame.screenshot.empty()) writeScreenshot(*renderer, w, h, frame.screenshot);
    if (quit && !s.screenshot.empty()) writeScreenshot(*renderer, w, h, s.screenshot);
    window->swap();  // vsync paces the loop
    ++frames;
    ++fpsFrames;
    const double since = std::chrono::duration<double>(Clock::now() - fpsStart).count();
    if (since >= 0.5) {
      fps = fpsFrames / since;
      fpsFrames = 0;
      fpsStart = Clock::now();
    }
  }
  logRate(frames, rig.latest().tick - firstTick, std::chrono::duration<double>(Clock::now() - start).count());
  for (auto* f : frontEnds) f->close();
  renderer.reset();
  return true;
}

}  // namespace facsrig
