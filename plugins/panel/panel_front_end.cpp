#include "plugins/panel/panel_front_end.hpp"

#include <SDL.h>
#include <backends/imgui_impl_opengl3.h>
#include <backends/imgui_impl_sdl.h>
#include <imgui.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace facsrig::plugins::panel {

PanelFrontEnd::PanelFrontEnd(PanelLink& link, PanelSettings settings, bool startOpen)
    : view_(link, std::move(settings)), shown_(startOpen) {}

PanelFrontEnd::~PanelFrontEnd() { close(); }

bool PanelFrontEnd::open(SDL_Window* window, void* glContext, std::string* error) {
  IMGUI_CHECKVERSION();
  context_ = ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no imgui.ini in the user's directory
  ImGui::StyleColorsDark();
  ImGui::GetStyle().WindowRounding = 0.0f;
  ImGui::GetStyle().Colors[ImGuiCol_WindowBg].w = 0.92f;
  if (!ImGui_ImplSDL2_InitForOpenGL(window, glContext) || !ImGui_ImplOpenGL3_Init("#version 330 core")) {
    *error = "panel: Dear ImGui could not start on this OpenGL context";
    close();
    return false;
  }
  return true;
}

void PanelFrontEnd::close() {
  if (!context_) return;
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplSDL2_Shutdown();
  ImGui::DestroyContext(context_);
  context_ = nullptr;
}

// The face is orbited by a left drag that starts on it and zoomed by the wheel
// over it; on the panel, the mouse is Dear ImGui's.
bool PanelFrontEnd::mouseEvent(const SDL_Event& e) {
  const bool overPanel = shown_ && mouseX_ < width_;
  auto button = [](Uint8 b) { return b == SDL_BUTTON_LEFT ? 0 : b == SDL_BUTTON_RIGHT ? 1 : b == SDL_BUTTON_MIDDLE ? 2 : -1; };
  PanelCamera& cam = view_.camera();
  switch (e.type) {
    case SDL_MOUSEMOTION:
      if (orbiting_) {
        cam.yaw = std::remainder(cam.yaw + float(e.motion.x - mouseX_) * 0.4f, 360.0f);
        cam.pitch = std::clamp(cam.pitch + float(e.motion.y - mouseY_) * 0.3f, -80.0f, 80.0f);
      }
      mouseX_ = float(e.motion.x);
      mouseY_ = float(e.motion.y);
      return true;
    case SDL_MOUSEBUTTONDOWN:
    case SDL_MOUSEBUTTONUP: {
      mouseX_ = float(e.button.x);
      mouseY_ = float(e.button.y);
      const int b = button(e.button.button);
      const bool down = e.type == SDL_MOUSEBUTTONDOWN;
      if (b >= 0 && shown_) {
        down_[b] = down;
        if (down) pressed_[b] = true;
      }
      if (b == 0) orbiting_ = down && !(shown_ && mouseX_ < width_);
      return true;
    }
    case SDL_MOUSEWHEEL:
      if (overPanel) wheel_ += float(e.wheel.y);
      else cam.zoom = std::clamp(cam.zoom * std::pow(1.1f, float(e.wheel.y)), 0.5f, 4.0f);
      return true;
    default: return false;
  }
}

bool PanelFrontEnd::event(const SDL_Event& e) {
  if (!context_) return false;
  if (e.type == SDL_KEYDOWN && e.key.keysym.sym == SDLK_F1 && !e.key.repeat) {
    shown_ = !shown_;
    return true;
  }
  if (e.type == SDL_MOUSEMOTION || e.type == SDL_MOUSEBUTTONDOWN || e.type == SDL_MOUSEBUTTONUP || e.type == SDL_MOUSEWHEEL)
    return mouseEvent(e);
  if (!shown_) return false;
  if (e.type == SDL_KEYDOWN || e.type == SDL_KEYUP || e.type == SDL_TEXTINPUT || e.type == SDL_WINDOWEVENT) {
    ImGui_ImplSDL2_ProcessEvent(&e);
    // Keys typed into a text field are not hotkeys.
    return e.type != SDL_WINDOWEVENT && ImGui::GetIO().WantTextInput;
  }
  return false;
}

void PanelFrontEnd::layout(runtime::WindowFrame& frame) {
  const PanelCamera& cam = view_.camera();
  frame.cameraView = cam.view;
  frame.orbitYaw = cam.yaw;
  frame.orbitPitch = cam.pitch;
  frame.zoom = cam.zoom;
  if (!context_ || !shown_ || frame.windowWidth <= 0) return;
  frame.faceLeft = int(std::lround(width_ * float(frame.width) / float(frame.windowWidth)));
  if (auto shot = view_.takeScreenshot(); !shot.empty()) frame.screenshot = shot;
  if (const float s = view_.takeRenderScale(); s != 0.0f) frame.renderScaleAsked = s;
}

// A crisp font at any pixel ratio: rasterised at the drawable's scale and
// drawn back at the window's, so text is the same size in points.
void PanelFrontEnd::rebuildFont(float ratio) {
  ImGuiIO& io = ImGui::GetIO();
  io.Fonts->Clear();
  ImFontConfig config;
  config.SizePixels = std::round(14.0f * ratio);
  io.Fonts->AddFontDefault(&config);
  io.FontGlobalScale = 1.0f / ratio;
  ImGui_ImplOpenGL3_DestroyFontsTexture();
  ImGui_ImplOpenGL3_CreateFontsTexture();
  fontRatio_ = ratio;
}

void PanelFrontEnd::draw(const runtime::WindowFrame& frame) {
  if (!context_ || !shown_ || frame.windowWidth <= 0) return;
  const float ratio = std::clamp(float(frame.width) / float(frame.windowWidth), 1.0f, 4.0f);
  ImGui_ImplOpenGL3_NewFrame();
  if (ratio != fontRatio_) rebuildFont(ratio);
  ImGui_ImplSDL2_NewFrame();
  ImGuiIO& io = ImGui::GetIO();
  io.MousePos = ImVec2(mouseX_, mouseY_);
  for (int b = 0; b < 3; ++b) {
    io.MouseDown[b] = down_[b] || pressed_[b];  // a click shorter than a frame still counts
    pressed_[b] = false;
  }
  io.MouseWheel = std::exchange(wheel_, 0.0f);
  ImGui::NewFrame();
  width_ = view_.draw(frame, std::clamp(width_, 260.0f, std::max(260.0f, frame.windowWidth * 0.7f)));
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace facsrig::plugins::panel
