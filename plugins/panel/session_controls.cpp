// Camera and capture (views, orbit, screenshot) and sessions: record to a
// timeline, open a timeline or OpenFace CSV and play/pause/scrub it, save the
// face as a preset (an API command file) or as a row of a pose timeline.
#include <imgui.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/au_catalog.hpp"
#include "plugins/panel/panel_view.hpp"
#include "runtime/rig_runtime.hpp"

namespace facsrig::plugins::panel {
namespace {

// A text field over a std::string (bounded: paths).
bool pathField(const char* label, const char* hint, std::string& value) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer, "%s", value.c_str());
  ImGui::SetNextItemWidth(-130.0f);
  const bool changed = ImGui::InputTextWithHint(label, hint, buffer, sizeof buffer);
  if (changed) value = buffer;
  return changed;
}

}  // namespace

void PanelView::drawCamera(const runtime::WindowFrame& frame) {
  static constexpr const char* kViews[] = {"front", "three-quarter", "profile"};
  for (const char* v : kViews) {
    if (v != kViews[0]) ImGui::SameLine();
    if (ImGui::RadioButton(v, camera_.view == v && camera_.yaw == 0 && camera_.pitch == 0)) {
      camera_ = PanelCamera{};
      camera_.view = v;
    }
    widgets_.noteLastItem(std::string("camera:") + v);
  }
  ImGui::SliderFloat("orbit", &camera_.yaw, -180.0f, 180.0f, "%.0f deg");
  ImGui::SliderFloat("tilt", &camera_.pitch, -80.0f, 80.0f, "%.0f deg");
  ImGui::SliderFloat("zoom", &camera_.zoom, 0.5f, 4.0f, "%.2fx");
  // The window's --render-scale: fewer pixels drawn for frame rate on a slow machine.
  struct Detail {
    const char* label;
    float scale;  // -1: auto
  };
  static constexpr Detail kDetails[] = {{"full", 1.0f}, {"75 %", 0.75f}, {"50 %", 0.5f}, {"auto", -1.0f}};
  ImGui::TextUnformatted("detail");
  for (const Detail& d : kDetails) {
    ImGui::SameLine();
    const bool on = d.scale < 0 ? frame.autoRenderScale : !frame.autoRenderScale && frame.renderScale == d.scale;
    if (ImGui::RadioButton(d.label, on) && !on) renderScale_ = d.scale;  // auto again would restart it
    widgets_.noteLastItem(std::string("detail:") + d.label);
  }
  if (frame.autoRenderScale) {
    ImGui::SameLine();
    ImGui::TextDisabled("(%.0f %%)", double(frame.renderScale) * 100.0);
  }
  if (ImGui::Button("screenshot")) screenshot_ = newPath("facsrig", "png");
  widgets_.noteLastItem("screenshot");
  if (!message_.empty()) ImGui::TextWrapped("%s", message_.c_str());
}

void PanelView::drawSession(const core::FaceState& face) {
  const PanelLink::Status st = link_.status();
  pathField("##record", "recording file (default: a new one)", recordPath_);
  ImGui::SameLine();
  if (!st.recording) {
    if (ImGui::Button("record")) {
      if (recordPath_.empty()) recordPath_ = newPath("panel-recording", "csv");
      link_.startRecording(recordPath_);
    }
  } else if (ImGui::Button("stop")) {
    link_.stopRecording();
    recordPath_.clear();
  }
  widgets_.noteLastItem("record");
  ImGui::SameLine();
  if (ImGui::Button("browse##record")) browser_.start(FileBrowser::Purpose::RecordInto, browseStart(recordPath_));
  widgets_.noteLastItem("browse:record");
  if (st.recording) ImGui::TextColored(ImVec4(1, 0.3f, 0.3f, 1), "recording %s: %llu rows", st.recordPath.c_str(),
                                       static_cast<unsigned long long>(st.recordRows));
  else if (!st.recordResult.empty()) ImGui::TextWrapped("%s", st.recordResult.c_str());

  ImGui::Separator();
  pathField("##open", "timeline or OpenFace CSV", openPath_);
  ImGui::SameLine();
  if (ImGui::Button("open")) openPerformance();
  widgets_.noteLastItem("open");
  ImGui::SameLine();
  if (ImGui::Button("browse##open")) browser_.start(FileBrowser::Purpose::Open, browseStart(openPath_));
  widgets_.noteLastItem("browse:open");
  if (auto chosen = browser_.draw(widgets_)) {
    if (browser_.purpose() == FileBrowser::Purpose::Open) {
      openPath_ = *chosen;
      openPerformance();
    } else {
      recordPath_ = newPathIn(*chosen, "panel-recording", "csv");
    }
  }
  drawPlayback();

  ImGui::Separator();
  if (ImGui::Button("save face as preset")) saveFace(face, false);
  widgets_.noteLastItem("save-preset");
  ImGui::SameLine();
  if (ImGui::Button("add row")) saveFace(face, true);
  widgets_.noteLastItem("save-row");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(70.0f);
  float t = float(rowTime_);
  if (ImGui::DragFloat("row time", &t, 0.05f, 0.0f, 3600.0f, "%.2f s")) rowTime_ = t;
}

// Loads on the main thread (the window's; the simulation keeps ticking) and
// hands the timeline to the simulation thread to play.
void PanelView::openPerformance() {
  auto loaded = loadPerformance(openPath_, session::PerformanceKind::Detect);
  if (auto* e = std::get_if<std::string>(&loaded)) {
    message_ = *e;
    return;
  }
  performance_ = std::move(std::get<session::Performance>(loaded));
  const auto dropped = dropUnsupported(performance_->timeline, link_.rig().controllerForSetup());
  message_ = "opened " + openPath_ + ": " + std::to_string(performance_->timeline.rows.size()) + " rows" +
             (dropped.empty() ? "" : ", " + std::to_string(dropped.size()) + " AUs this face lacks dropped");
  link_.play(performance_->timeline);
}

// Where browsing starts: the field's directory when it names one, else --panel-dir.
std::string PanelView::browseStart(const std::string& field) const {
  std::error_code ec;
  const std::filesystem::path p(field);
  if (!field.empty() && std::filesystem::is_directory(p, ec)) return field;
  if (p.has_parent_path() && std::filesystem::is_directory(p.parent_path(), ec)) return p.parent_path().string();
  return settings_.directory;
}

void PanelView::drawPlayback() {
  const PanelLink::Status st = link_.status();
  if (!st.loaded || !performance_) return;
  if (ImGui::Button(st.playing ? "pause" : "play")) {
    if (st.playing) link_.pause(true);
    else if (st.position >= st.duration) link_.play(performance_->timeline);
    else link_.pause(false);
  }
  widgets_.noteLastItem("play");
  ImGui::SameLine();
  if (ImGui::Button("unload")) {
    link_.stopPlayback();
    performance_.reset();
    return;
  }
  ImGui::SameLine();
  if (!ImGui::IsItemActive()) scrub_ = float(st.position);
  ImGui::SetNextItemWidth(-1.0f);
  ImGui::SliderFloat("##scrub", &scrub_, 0.0f, float(st.duration), "%.2f s");
  widgets_.noteLastItem("scrub");
  if (ImGui::IsItemDeactivatedAfterEdit()) link_.seek(scrub_);
}

// A preset: the API command that makes this face again (send it with any UDP
// client). A row: appended to a pose timeline (every channel's target), so
// clicking poses builds a stimulus for `facsrig play`.
void PanelView::saveFace(const core::FaceState& face, bool asRow) {
  if (!asRow) {
    const std::string path = newPath("face", "json");
    nlohmann::json aus = core::Api::channelValues(face.target, false);
    std::ofstream out(path);
    out << nlohmann::json{{"cmd", "set"}, {"aus", aus}}.dump() << "\n";
    message_ = out ? "saved preset " + path : "could not write " + path;
    return;
  }
  if (savePath_.empty()) savePath_ = newPath("panel-poses", "csv");
  const bool fresh = !std::filesystem::exists(savePath_);
  std::ofstream out(savePath_, std::ios::app);
  if (fresh) {
    out << "# facsrig panel poses\ntime";
    for (const core::Channel& c : core::channels()) out << ',' << c.name;
    out << '\n';
  }
  char cell[32];
  std::snprintf(cell, sizeof cell, "%.3f", rowTime_);
  const std::string time = cell;
  out << time;
  for (const core::Channel& c : core::channels()) {
    std::snprintf(cell, sizeof cell, ",%.3f", face.target[c.id]);
    out << cell;
  }
  out << '\n';
  message_ = out ? "row at " + time + " s added to " + savePath_
                 : "could not write " + savePath_;
  rowTime_ += 1.0;
}

}  // namespace facsrig::plugins::panel
