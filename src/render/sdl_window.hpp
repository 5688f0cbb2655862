// The live window: an SDL2 window with an OpenGL 3.3 core context, vsync and
// fullscreen toggling. Events come out as plain WindowEvents so the app needs
// no SDL headers. Only window, keyboard and mouse events are taken from
// SDL's queue; joystick and controller events stay for the input devices.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "render/gl_context.hpp"

struct SDL_Window;
union SDL_Event;

namespace facsrig::render {

struct WindowEvent {
  enum class Type { Quit, Key } type = Type::Quit;
  // Key events: the key as typed for printable keys ('1', 'h'), or a name
  // for others ("F11", "Escape").
  std::string key;
};

class SdlWindow : public GlContext {
 public:
  struct Options {
    std::string title = "facsrig";
    int width = 960, height = 960;
    bool vsync = true;
    bool hidden = false;  // tests: create without showing
  };
  // Null with a message when there is no usable display or GL 3.3 context.
  static std::unique_ptr<SdlWindow> create(const Options& options, std::string* error);
  ~SdlWindow() override;
  const GlApi& gl() const override { return gl_; }

  void drawableSize(int& width, int& height) const;
  // The refresh rate of the display the window is on, in Hz; 0 when SDL does not know it.
  int refreshRate() const;
  void swap();
  void toggleFullscreen();
  // `consume` sees every window, keyboard and mouse event first (a front
  // end such as the panel); the events it returns true for are not translated.
  std::vector<WindowEvent> pollEvents(const std::function<bool(const SDL_Event&)>& consume = {});
  // For front ends that draw with their own SDL/OpenGL code (Dear ImGui).
  SDL_Window* sdlWindow() const { return window_; }
  void* glContext() const { return context_; }
  void windowSize(int& width, int& height) const;
  std::string version() const;

 private:
  SdlWindow() = default;
  SDL_Window* window_ = nullptr;
  void* context_ = nullptr;
  bool fullscreen_ = false;
  GlApi gl_;
};

// True when a display is named (DISPLAY or WAYLAND_DISPLAY) - the window is
// tried only then.
bool displayAvailable();

}  // namespace facsrig::render
