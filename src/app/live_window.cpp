#include "live_window.hpp"

#include <chrono>
#include <ctime>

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

}  // namespace

bool runLiveWindow(RigRuntime& rig, const WindowSettings& s, const sigset_t& signals, std::string* error) {
  auto aa = render::antialiasingByName(s.antialiasing).value_or(render::Antialiasing::Fxaa);
  render::SdlWindow::Options wo;
  wo.title = "facsrig - " + rig.profile().source();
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
  int lastW = 0, lastH = 0;
  render::Camera camera;
  bool quit = false;
  while (!quit) {
    for (const auto& e : window->pollEvents()) {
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
    int w = 0, h = 0;
    window->drawableSize(w, h);
    if (w <= 0 || h <= 0) continue;
    if (w != lastW || h != lastH) {
      camera = render::frameBounds(bounds, render::CameraView::Front, float(w) / float(h));
      lastW = w;
      lastH = h;
    }
    std::string drawError;
    if (!renderer->draw(camera, w, h, 0, aa, &drawError)) {
      *error = "window: " + drawError;
      return false;
    }
    if (overlay) {
      const Image o = drawOverlay(state, {fps, rig.status()}, h >= 1400 ? 3 : h >= 800 ? 2 : 1);
      renderer->drawOverlay(o.rgba.data(), o.width, o.height, 8, 8, w, h, 0);
    }
    if (quit && !s.screenshot.empty()) {
      Image shot;
      shot.width = w;
      shot.height = h;
      renderer->readPixels(0, w, h, shot.rgba);
      std::string err;
      if (writePng(shot, s.screenshot, &err)) logInfo("window: screenshot " + s.screenshot);
      else logError("window: " + err);
    }
    window->swap();  // vsync paces the loop
    ++fpsFrames;
    const double since = std::chrono::duration<double>(Clock::now() - fpsStart).count();
    if (since >= 0.5) {
      fps = fpsFrames / since;
      fpsFrames = 0;
      fpsStart = Clock::now();
    }
  }
  renderer.reset();
  return true;
}

}  // namespace facsrig
