#include "render/sdl_window.hpp"

#include "render/rasteriser_threads.hpp"

#include <SDL.h>

#include <algorithm>
#include <cstdlib>

namespace facsrig::render {

namespace {
void* sdlProc(const char* name, void*) { return SDL_GL_GetProcAddress(name); }
}  // namespace

bool displayAvailable() {
  const char* x = std::getenv("DISPLAY");
  const char* w = std::getenv("WAYLAND_DISPLAY");
  return (x && *x) || (w && *w);
}

std::unique_ptr<SdlWindow> SdlWindow::create(const Options& o, std::string* error) {
  chooseRasteriserThreads();  // for llvmpipe, when there is no GPU (a no-op after main's)
  if (SDL_InitSubSystem(SDL_INIT_VIDEO) != 0) {
    if (error) *error = std::string("SDL video: ") + SDL_GetError();
    return nullptr;
  }
  std::unique_ptr<SdlWindow> w(new SdlWindow());
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_CORE);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 3);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 3);
  SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
  SDL_GL_SetAttribute(SDL_GL_DEPTH_SIZE, 24);
  Uint32 flags = SDL_WINDOW_OPENGL | SDL_WINDOW_RESIZABLE | SDL_WINDOW_ALLOW_HIGHDPI;
  flags |= o.hidden ? SDL_WINDOW_HIDDEN : SDL_WINDOW_SHOWN;
  w->window_ = SDL_CreateWindow(o.title.c_str(), SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, o.width, o.height, flags);
  if (!w->window_) {
    if (error) *error = std::string("SDL window: ") + SDL_GetError();
    SDL_QuitSubSystem(SDL_INIT_VIDEO);
    return nullptr;
  }
  w->context_ = SDL_GL_CreateContext(w->window_);
  if (!w->context_) {
    if (error) *error = std::string("SDL OpenGL 3.3 core context: ") + SDL_GetError();
    return nullptr;  // the destructor closes the window
  }
  SDL_GL_MakeCurrent(w->window_, w->context_);
  // Adaptive vsync when offered, else plain vsync.
  if (o.vsync && SDL_GL_SetSwapInterval(-1) != 0) SDL_GL_SetSwapInterval(1);
  if (!o.vsync) SDL_GL_SetSwapInterval(0);
  if (!w->gl_.load(&sdlProc, nullptr, error)) return nullptr;
  return w;
}

SdlWindow::~SdlWindow() {
  if (context_) SDL_GL_DeleteContext(context_);
  if (window_) {
    SDL_DestroyWindow(window_);
    SDL_QuitSubSystem(SDL_INIT_VIDEO);
  }
}

void SdlWindow::drawableSize(int& width, int& height) const { SDL_GL_GetDrawableSize(window_, &width, &height); }

int SdlWindow::refreshRate() const {
  SDL_DisplayMode mode{};
  return SDL_GetWindowDisplayMode(window_, &mode) == 0 ? std::max(mode.refresh_rate, 0) : 0;
}

void SdlWindow::swap() { SDL_GL_SwapWindow(window_); }

void SdlWindow::toggleFullscreen() {
  fullscreen_ = !fullscreen_;
  SDL_SetWindowFullscreen(window_, fullscreen_ ? SDL_WINDOW_FULLSCREEN_DESKTOP : 0);
}

void SdlWindow::windowSize(int& width, int& height) const { SDL_GetWindowSize(window_, &width, &height); }

std::vector<WindowEvent> SdlWindow::pollEvents(const std::function<bool(const SDL_Event&)>& consume) {
  std::vector<WindowEvent> out;
  SDL_PumpEvents();
  SDL_Event e;
  // SDL_QUIT .. the last mouse event: application, window, keyboard, mouse.
  while (SDL_PeepEvents(&e, 1, SDL_GETEVENT, SDL_QUIT, SDL_MOUSEWHEEL) > 0) {
    if (consume && consume(e)) continue;
    if (e.type == SDL_QUIT) out.push_back({WindowEvent::Type::Quit, {}});
    if (e.type == SDL_WINDOWEVENT && e.window.event == SDL_WINDOWEVENT_CLOSE)
      out.push_back({WindowEvent::Type::Quit, {}});
    if (e.type == SDL_KEYDOWN && !e.key.repeat) {
      const SDL_Keycode k = e.key.keysym.sym;
      std::string name;
      if (k >= 32 && k < 127) name = std::string(1, char(k));
      else if (k == SDLK_ESCAPE) name = "Escape";
      else if (k == SDLK_F11) name = "F11";
      else if (k == SDLK_RETURN && (e.key.keysym.mod & KMOD_ALT)) name = "Alt+Return";
      else name = SDL_GetKeyName(k);
      out.push_back({WindowEvent::Type::Key, name});
    }
  }
  // Gamepads are read by polling their state (devices/), not from events:
  // drop their events so a moving stick can never fill SDL's queue and crowd
  // out the window's own events.
  SDL_FlushEvents(SDL_JOYAXISMOTION, SDL_CONTROLLERSENSORUPDATE);
  return out;
}

std::string SdlWindow::version() const {
  const auto* v = gl_.GetString(GL_VERSION);
  const auto* r = gl_.GetString(GL_RENDERER);
  return std::string(v ? reinterpret_cast<const char*>(v) : "?") + ", " + (r ? reinterpret_cast<const char*>(r) : "?");
}

}  // namespace facsrig::render
