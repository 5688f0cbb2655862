// A front end of the live window: something drawn over or beside the face
// (the control panel) that sees the window's input first. Plug-ins register
// one with RigRuntime::addWindowFrontEnd in attach(); the window (src/app)
// calls it on the main thread, with its OpenGL context current:
//
//   open() once; then every frame: event() for each SDL event (true: used,
//   the window does not act on it), layout() before the face is drawn (where
//   the face goes, the camera, requests), draw() after the face; close() once.
//
// SDL and the renderer stay out of this header: the events and the window are
// SDL's own types, declared here only by name.
#pragma once

#include <string>

union SDL_Event;
struct SDL_Window;

namespace facsrig::runtime {

// One frame of the window, filled by the window and adjusted by front ends.
struct WindowFrame {
  int width = 0, height = 0;              // drawable, in pixels
  int windowWidth = 0, windowHeight = 0;  // in window points (HiDPI: fewer than pixels)
  double fps = 0.0;                       // the window's recent frame rate
  // Filled after layout(), with what a front end asked in force, for draw():
  float renderScale = 1.0f;               // the share of pixels across and down the face is drawn at
  bool autoRenderScale = false;           // that share is picked each moment (--render-scale auto)

  // Set by front ends in layout():
  int faceLeft = 0;                   // pixels on the left the face must leave free
  std::string cameraView = "front";   // front, three-quarter, profile
  float orbitYaw = 0.0f;              // degrees around the face, added to the view
  float orbitPitch = 0.0f;            // degrees
  float zoom = 1.0f;                  // > 1 moves closer
  std::string screenshot;             // write this frame (face and panel) to this PNG
  float renderScaleAsked = 0.0f;      // a new --render-scale from now: a share (0.25-1), -1 auto, 0 none
};

class WindowFrontEnd {
 public:
  virtual ~WindowFrontEnd() = default;
  // The GL context of `window` is current. False with a message: the window
  // runs without this front end.
  virtual bool open(SDL_Window* window, void* glContext, std::string* error) = 0;
  // True when the front end used the event (a click on the panel, a key typed
  // into its search box), so the window does not act on it too.
  virtual bool event(const SDL_Event& event) = 0;
  virtual void layout(WindowFrame& frame) = 0;
  virtual void draw(const WindowFrame& frame) = 0;
  virtual void close() = 0;
};

}  // namespace facsrig::runtime
