// The panel's content, drawn with Dear ImGui each frame on the main thread:
// AU sliders, expressions, camera and capture, sessions, devices. It reads
// the latest published face and changes it only through PanelLink.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/au_controller.hpp"
#include "runtime/device_readings.hpp"
#include "plugins/panel/file_browser.hpp"
#include "plugins/panel/panel_link.hpp"
#include "session/performance.hpp"

namespace facsrig::runtime {
struct WindowFrame;
}

namespace facsrig::plugins::panel {

// Where a labelled control was drawn last frame, in window points: tests and
// scripted demos click there with synthetic SDL events.
struct WidgetRect {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  float x(float fraction) const { return x0 + (x1 - x0) * fraction; }
  float centerY() const { return (y0 + y1) * 0.5f; }
};

class WidgetMap {
 public:
  void beginFrame() { ++frame_; }
  void noteLastItem(const std::string& id);  // after ImGui::SomeWidget(...)
  // Only widgets drawn in the last frame: a folded section's are gone.
  std::optional<WidgetRect> find(const std::string& id) const;

 private:
  std::map<std::string, std::pair<WidgetRect, std::uint64_t>> rects_;  // and the frame it was drawn in
  std::uint64_t frame_ = 0;
};

// The face's camera as the panel and the mouse set it.
struct PanelCamera {
  std::string view = "front";  // front, three-quarter, profile
  float yaw = 0.0f, pitch = 0.0f, zoom = 1.0f;
};

// The next change's dynamics, for presets and sliders.
struct ChangeStyle {
  float intensity = 5.0f;  // presets, 0-5
  float speed = 0.1f;      // per 1/60 s; 0 = the engine's default
  bool envelope = false;   // a timed onset/apex/offset instead of the speed
  float onset = 0.5f, apex = 1.0f, offset = 0.5f;  // s; apex < 0 holds
};

struct PanelSettings {
  std::string directory = ".";  // where recordings, screenshots and saved faces go
};

class PanelView {
 public:
  PanelView(PanelLink& link, PanelSettings settings);
  // Draws the panel window at the left edge, `width` points wide and the
  // window's height; returns the width the user left it at.
  float draw(const runtime::WindowFrame& frame, float width);
  PanelCamera& camera() { return camera_; }
  const WidgetMap& widgets() const { return widgets_; }
  const FileBrowser& browser() const { return browser_; }
  // A screenshot asked for this frame (empty: none); taken once.
  std::string takeScreenshot();
  // A render scale picked this frame (0: none; -1: auto); taken once.
  float takeRenderScale();

 private:
  void drawAuSliders(const core::FaceState& face);
  void drawAuRow(const core::AuInfo& au, const core::FaceState& face);
  bool drawChannelSlider(const std::string& id, const std::string& label, const std::vector<core::ChannelId>& channels,
                         const core::FaceState& face);
  void drawExpressions(const core::FaceState& face);
  void drawCamera(const runtime::WindowFrame& frame);
  void drawSession(const core::FaceState& face);
  void drawPlayback();
  void drawDevices();
  void drawDevice(std::size_t index, const runtime::DeviceReading& d);
  void drawHead();
  void sendTargets(const std::vector<core::ChannelId>& channels, double value);
  void saveFace(const core::FaceState& face, bool asRow);
  std::string newPath(const std::string& stem, const std::string& ext) const { return newPathIn(settings_.directory, stem, ext); }
  static std::string newPathIn(const std::string& dir, const std::string& stem, const std::string& ext);
  void openPerformance();
  std::string browseStart(const std::string& field) const;

  PanelLink& link_;
  PanelSettings settings_;
  PanelCamera camera_;
  ChangeStyle style_;
  WidgetMap widgets_;
  FileBrowser browser_;
  std::string search_;
  std::map<int, bool> split_;  // lateral AUs shown as L and R
  std::string screenshot_;
  float renderScale_ = 0.0f;
  std::string recordPath_, openPath_, savePath_;
  double rowTime_ = 0.0;       // the time of the next saved timeline row
  std::optional<session::Performance> performance_;
  std::string message_;        // the last file message (opened, saved, refused)
  float scrub_ = 0.0f;
  bool frozen_ = false;
  int identity_ = 0, skin_ = 5;
  std::string eyes_;       // as the panel last set it (FaceState does not carry it)
};

}  // namespace facsrig::plugins::panel
