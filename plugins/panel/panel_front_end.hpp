// The panel as a window front end: a Dear ImGui context on the window's SDL2
// + OpenGL 3.3 context, F1 to show and hide, the mouse orbit and zoom of the
// face, and a font rebuilt for the drawable/window ratio (HiDPI).
//
// Mouse input is taken from SDL's events, not from SDL's polled mouse state
// (what the 1.86 SDL backend reads), so synthetic events drive it exactly
// like a real mouse: tests click and drag with SDL_PushEvent.
#pragma once

#include <memory>
#include <optional>

#include "plugins/panel/panel_view.hpp"
#include "runtime/window_front_end.hpp"

struct ImGuiContext;

namespace facsrig::plugins::panel {

class PanelFrontEnd : public runtime::WindowFrontEnd {
 public:
  PanelFrontEnd(PanelLink& link, PanelSettings settings, bool startOpen);
  ~PanelFrontEnd() override;

  bool open(SDL_Window* window, void* glContext, std::string* error) override;
  bool event(const SDL_Event& event) override;
  void layout(runtime::WindowFrame& frame) override;
  void draw(const runtime::WindowFrame& frame) override;
  void close() override;

  bool shown() const { return shown_; }
  const PanelView& view() const { return view_; }

 private:
  bool mouseEvent(const SDL_Event& e);
  void rebuildFont(float pixelRatio);

  PanelView view_;
  bool shown_;
  ImGuiContext* context_ = nullptr;
  float width_ = 420.0f;       // points
  float fontRatio_ = 0.0f;     // the pixel ratio the font atlas was built for
  // The mouse as the events left it.
  float mouseX_ = -1e6f, mouseY_ = -1e6f;
  bool down_[3] = {false, false, false};
  bool pressed_[3] = {false, false, false};  // went down since the last frame
  bool orbiting_ = false;      // a drag that started on the face
  float wheel_ = 0.0f;
};

}  // namespace facsrig::plugins::panel
