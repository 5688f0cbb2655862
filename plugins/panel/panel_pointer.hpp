// Synthetic input for the panel tests: SDL events pushed into SDL's queue,
// aimed at the widgets the panel drew in its last frame. Each step draws a
// frame, so Dear ImGui sees hover, press and release apart.
#pragma once

#include <SDL.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <functional>
#include <memory>
#include <string>

#include "plugins/panel/panel_front_end.hpp"
#include "render/sdl_window.hpp"

namespace facsrig::test {

// The panel fixtures' window: hidden, at the live window's default size.
inline std::unique_ptr<render::SdlWindow> hiddenPanelWindow(std::string* error) {
  render::SdlWindow::Options wo;
  wo.width = 1280;
  wo.height = 720;
  wo.hidden = true;
  return render::SdlWindow::create(wo, error);
}

class PanelPointer {
 public:
  // The fixture's window and panel, read when used (set up after this is made).
  PanelPointer(const std::unique_ptr<render::SdlWindow>& window, plugins::panel::PanelFrontEnd* const& panel,
               std::function<void()> frame)
      : window_(window), panel_(panel), frame_(std::move(frame)) {}

  void move(float x, float y) {
    SDL_Event e{};
    e.type = SDL_MOUSEMOTION;
    e.motion.windowID = windowId();
    e.motion.x = int(x);
    e.motion.y = int(y);
    push(e);
  }
  void button(bool down, float x, float y) {
    SDL_Event e{};
    e.type = down ? SDL_MOUSEBUTTONDOWN : SDL_MOUSEBUTTONUP;
    e.button.windowID = windowId();
    e.button.button = SDL_BUTTON_LEFT;
    e.button.state = down ? SDL_PRESSED : SDL_RELEASED;
    e.button.clicks = 1;
    e.button.x = int(x);
    e.button.y = int(y);
    push(e);
  }
  void type(const char* text) {
    SDL_Event e{};
    e.type = SDL_TEXTINPUT;
    e.text.windowID = windowId();
    std::snprintf(e.text.text, sizeof e.text.text, "%s", text);
    push(e);
  }
  // A widget drawn in the last frame, inside the 720-point-high test window.
  plugins::panel::WidgetRect widget(const std::string& id) {
    auto r = panel_->view().widgets().find(id);
    EXPECT_TRUE(r) << "no widget " << id;
    if (!r) return {};
    EXPECT_LT(r->y1, 720.0f) << id << " is below the window";
    return *r;
  }
  void click(const std::string& id) {
    const plugins::panel::WidgetRect r = widget(id);
    move(r.x(0.5f), r.centerY());
    frame_();
    button(true, r.x(0.5f), r.centerY());
    frame_();
    button(false, r.x(0.5f), r.centerY());
    frame_();
    frame_();
  }
  // Presses at `from` and drags to `to` (fractions of the widget's width).
  void drag(const std::string& id, float from, float to) {
    const plugins::panel::WidgetRect r = widget(id);
    const float y = r.centerY();
    move(r.x(from), y);
    frame_();
    button(true, r.x(from), y);
    frame_();
    for (int i = 1; i <= 4; ++i) {
      move(r.x(from + (to - from) * float(i) / 4.0f), y);
      frame_();
    }
    button(false, r.x(to), y);
    frame_();
    frame_();
  }

 private:
  Uint32 windowId() const { return SDL_GetWindowID(window_->sdlWindow()); }
  void push(SDL_Event e) { ASSERT_EQ(SDL_PushEvent(&e), 1) << SDL_GetError(); }

  const std::unique_ptr<render::SdlWindow>& window_;
  plugins::panel::PanelFrontEnd* const& panel_;
  std::function<void()> frame_;
};

}  // namespace facsrig::test
