#include "plugins/panel/panel_view.hpp"

#include <imgui.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <algorithm>
#include <filesystem>

#include "runtime/rig_runtime.hpp"
#include "runtime/window_front_end.hpp"

namespace facsrig::plugins::panel {

void WidgetMap::noteLastItem(const std::string& id) {
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  rects_[id] = {WidgetRect{a.x, a.y, b.x, b.y}, frame_};
}

std::optional<WidgetRect> WidgetMap::find(const std::string& id) const {
  auto it = rects_.find(id);
  if (it == rects_.end() || it->second.second != frame_) return std::nullopt;
  return it->second.first;
}

PanelView::PanelView(PanelLink& link, PanelSettings settings) : link_(link), settings_(std::move(settings)) {}

std::string PanelView::takeScreenshot() { return std::exchange(screenshot_, std::string()); }

float PanelView::takeRenderScale() { return std::exchange(renderScale_, 0.0f); }

// DIR/stem-YYYYMMDD-HHMMSS.ext, with -2, -3 ... when taken: the recorder and
// the screenshots never overwrite a file.
std::string PanelView::newPathIn(const std::string& directory, const std::string& stem, const std::string& ext) {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &utc);
  const std::filesystem::path dir(directory);
  std::string path = (dir / (stem + "-" + stamp + "." + ext)).string();
  for (int n = 2; std::filesystem::exists(path) && n < 1000; ++n)
    path = (dir / (stem + "-" + stamp + "-" + std::to_string(n) + "." + ext)).string();
  return path;
}

float PanelView::draw(const runtime::WindowFrame& frame, float width) {
  const core::FaceState face = link_.rig().latest();
  widgets_.beginFrame();
  ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(width, float(frame.windowHeight)), ImGuiCond_Always);
  ImGui::SetNextWindowSizeConstraints(ImVec2(260, 0), ImVec2(frame.windowWidth * 0.7f, 1e6f));
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoTitleBar;
  ImGui::Begin("facsrig panel", nullptr, flags);
  char detail[32] = "";
  if (frame.autoRenderScale || frame.renderScale < 1.0f)
    std::snprintf(detail, sizeof detail, "  detail %.0f %%%s", double(frame.renderScale) * 100.0,
                  frame.autoRenderScale ? " auto" : "");
  ImGui::Text("facsrig panel  %.0f fps  tick %llu%s", frame.fps, static_cast<unsigned long long>(face.tick), detail);
  ImGui::TextDisabled("F1 hides; drag on the face to orbit, wheel to zoom");
  const PanelLink::Status st = link_.status();
  if (!st.lastError.empty()) ImGui::TextColored(ImVec4(1, 0.5f, 0.4f, 1), "%s", st.lastError.c_str());
  // Each section's header is noted too, so a test (or a scripted demo) can fold it.
  auto section = [&](const char* name, ImGuiTreeNodeFlags flags) {
    const bool open = ImGui::CollapsingHeader(name, flags);
    widgets_.noteLastItem(std::string("section:") + name);
    return open;
  };
  const ImGuiTreeNodeFlags open = ImGuiTreeNodeFlags_DefaultOpen;
  if (section("Action Units", open)) drawAuSliders(face);
  if (section("Expression", open)) drawExpressions(face);
  if (section("Camera and capture", open)) drawCamera(frame);
  if (section("Record and play", open)) drawSession(face);
  if (section("Head", 0)) drawHead();
  if (section("Devices", open)) drawDevices();
  const float used = ImGui::GetWindowWidth();
  ImGui::End();
  return used;
}

// The new head's identity, Monk skin tone and iris colour, through the API
// commands `identity` and `appearance` (branch `face`); a build without them
// refuses the command and the panel shows why.
void PanelView::drawHead() {
  ImGui::SetNextItemWidth(120.0f);
  ImGui::InputInt("identity", &identity_);
  identity_ = std::max(0, identity_);
  ImGui::SameLine();
  if (ImGui::Button("apply##identity")) link_.send({{"cmd", "identity"}, {"index", identity_}});
  widgets_.noteLastItem("identity");
  ImGui::SameLine();
  if (ImGui::Button("next##identity")) link_.send({{"cmd", "identity"}, {"index", ++identity_}});
  widgets_.noteLastItem("identity:next");
  ImGui::SetNextItemWidth(160.0f);
  ImGui::SliderInt("##skin", &skin_, 1, 10);
  widgets_.noteLastItem("skin");  // the slider alone, without its label: a click at x% is x% of the scale
  if (ImGui::IsItemDeactivatedAfterEdit()) link_.send({{"cmd", "appearance"}, {"skin", skin_}});  // on release
  ImGui::SameLine();
  ImGui::TextUnformatted("skin (Monk 1-10)");
  static constexpr const char* kEyes[] = {"brown", "hazel", "green", "blue", "grey"};
  for (const char* e : kEyes) {
    if (e != kEyes[0]) ImGui::SameLine();
    if (ImGui::RadioButton(e, eyes_ == e)) {
      eyes_ = e;
      link_.send({{"cmd", "appearance"}, {"eyes", eyes_}});
    }
    widgets_.noteLastItem(std::string("eyes:") + e);
  }
  ImGui::TextDisabled("0 = the generic face; N >= 1 a reproducible random one");
}

void PanelView::drawDevices() {
  const auto lines = link_.rig().status();
  for (const auto& [key, value] : lines) ImGui::Text("%s: %s", key.c_str(), value.c_str());
  const auto readings = link_.rig().deviceReadings().latest();
  if (!readings || readings->devices.empty()) {
    ImGui::TextDisabled(readings ? "no device attached (plug a pad in, or --device-replay)"
                                 : "no live device readings (devices off or not started)");
    return;
  }
  for (std::size_t i = 0; i < readings->devices.size(); ++i) drawDevice(i, readings->devices[i]);
}

// One device: its mapping, bank and mode, and per control of the active bank
// the input as the device sends it, the drive after shaping and what it moves.
void PanelView::drawDevice(std::size_t index, const runtime::DeviceReading& d) {
  ImGui::PushID(int(index));
  ImGui::Text("%s", d.name.empty() ? d.key.c_str() : d.name.c_str());
  widgets_.noteLastItem("device:" + std::to_string(index));
  ImGui::TextDisabled("mapping %s (%s)", d.mapping.c_str(), d.file.c_str());
  ImGui::Text("bank %s, %s%s%s", d.bank.c_str(), d.mode.c_str(), d.emotion.empty() ? "" : ": ", d.emotion.c_str());
  const ImGuiTableFlags flags = ImGuiTableFlags_SizingStretchProp | ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV;
  if (ImGui::BeginTable("controls", 4, flags)) {
    ImGui::TableSetupColumn("control");
    ImGui::TableSetupColumn("input");
    ImGui::TableSetupColumn("drive");
    ImGui::TableSetupColumn("moves", ImGuiTableColumnFlags_WidthStretch, 2.0f);
    ImGui::TableHeadersRow();
    for (const runtime::ControlReading& c : d.controls) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(c.control.c_str());
      widgets_.noteLastItem("device:" + std::to_string(index) + ":" + c.control);
      ImGui::TableNextColumn();
      if (c.known) ImGui::Text("%+.2f", c.input);
      else ImGui::TextDisabled("-");
      ImGui::TableNextColumn();
      if (c.role == "binding" || c.role == "intensity") {
        ImGui::ProgressBar(float(c.drive), ImVec2(-1.0f, 0.0f), "");
      } else {
        ImGui::TextDisabled("%s", c.role.c_str());
      }
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(c.moves.c_str());
    }
    ImGui::EndTable();
  }
  ImGui::PopID();
}

}  // namespace facsrig::plugins::panel
