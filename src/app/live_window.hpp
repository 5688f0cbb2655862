// The live window: shows the running rig on the main thread. It reads the
// latest published FaceState each frame and posts hotkey actions to the
// simulation thread, so it never blocks the tick loop or the API.
#pragma once

#include <csignal>
#include <functional>
#include <string>

#include "render/appearance.hpp"
#include "model/model.hpp"

namespace facsrig::runtime {
class RigRuntime;
}

namespace facsrig::app {

struct WindowSettings {
  model::Model* model = nullptr;  // required
  std::string antialiasing = "fxaa";
  // Share of the pixels across and down the face is drawn at (Renderer::setRenderScale);
  // negative: picked each moment to keep 60 fps (RenderScaleGovernor).
  float renderScale = 1.0f;
  double duration = 0.0;          // s; 0 = until closed or interrupted
  std::string screenshot;         // PNG of the last frame, written on exit
  bool overlay = false;
  int width = 960, height = 960;  // the window's first size, in points
  std::function<bool()> done;     // closes the window when true (a timeline has ended)
  render::AppearanceRuntime* appearance = nullptr;  // live identity / skin / eye changes
};

// Runs until Esc, the window's close button, a signal in `signals`, the
// duration or `done`. Returns false (with *error) when no window could be opened.
bool runLiveWindow(runtime::RigRuntime& rig, const WindowSettings& settings, const sigset_t& signals, std::string* error);

}  // namespace facsrig::app
