#include "plugins/panel/panel_view.hpp"

#include <imgui.h>

#include <chrono>
#include <ctime>
#include <algorithm>
#include <filesystem>

#include "runtime/rig_runtime.hpp"
#include "runtime/window_front_end.hpp"

namespace facsrig {

void WidgetMap::noteLastItem(const std::string& id) {
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  rects_[id] = WidgetRect{a.x, a.y, b.x, b.y};
}

std::optional<WidgetRect> WidgetMap::find(const std::string& id) const {
  auto it = rects_.find(id);
  if (it == rects_.end()) return std::nullopt;
  return it->second;
}

PanelView::PanelView(PanelLink& link, PanelSettings settings) : link_(link), settings_(std::move(settings)) {}

std::string PanelView::takeScreenshot() { return std::exchange(screenshot_, std::string()); }

// DIR/stem-YYYYMMDD-HHMMSS.ext, with -2, -3 ... when taken: the recorder and
// the screenshots never overwrite a file.
std::string PanelView::newPath(const std::string& stem, const std::string& ext) const {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &utc);
  const std::filesystem::path dir(settings_.directory);
  std::string path = (dir / (stem + "-" + stamp + "." + ext)).string();
  for (int n = 2; std::filesystem::exists(path) && n < 1000; ++n)
    path = (dir / (stem + "-" + stamp + "-" + std::to_string(n) + "." + ext)).string();
  return path;
}

float PanelView::draw(const WindowFrame& frame, float width) {
  const FaceState face = link_.rig().latest();
  ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(width, float(frame.windowHeight)), ImGuiCond_Always);
  ImGui::SetNextWindowSizeConstraints(ImVec2(260, 0), ImVec2(frame.windowWidth * 0.7f, 1e6f));
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoTitleBar;
  ImGui::Begin("facsrig panel", nullptr, flags);
  ImGui::Text("facsrig panel  %.0f fps  tick %llu", frame.fps, static_cast<unsigned long long>(face.tick));
  ImGui::TextDisabled("F1 hides; drag on the face to orbit, wheel to zoom");
  const PanelLink::Status st = link_.status();
  if (!st.lastError.empty()) ImGui::TextColored(ImVec4(1, 0.5f, 0.4f, 1), "%s", st.lastError.c_str());
  if (ImGui::CollapsingHeader("Action Units", ImGuiTreeNodeFlags_DefaultOpen)) drawAuSliders(face);
  if (ImGui::CollapsingHeader("Expression", ImGuiTreeNodeFlags_DefaultOpen)) drawExpressions(face);
  if (ImGui::CollapsingHeader("Camera and capture", ImGuiTreeNodeFlags_DefaultOpen)) drawCamera();
  if (ImGui::CollapsingHeader("Record and play", ImGuiTreeNodeFlags_DefaultOpen)) drawSession(face);
  if (ImGui::CollapsingHeader("Head")) drawHead();
  if (ImGui::CollapsingHeader("Devices", ImGuiTreeNodeFlags_DefaultOpen)) drawDevices();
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
  ImGui::SliderInt("skin (Monk 1-10)", &skin_, 1, 10);
  if (ImGui::IsItemDeactivatedAfterEdit()) link_.send({{"cmd", "appearance"}, {"skin", skin_}});  // on release
  static constexpr const char* kEyes[] = {"brown", "hazel", "green", "blue", "grey"};
  for (const char* e : kEyes) {
    if (e != kEyes[0]) ImGui::SameLine();
    if (ImGui::RadioButton(e, eyes_ == e)) {
      eyes_ = e;
      link_.send({{"cmd", "appearance"}, {"eyes", eyes_}});
    }
  }
  ImGui::TextDisabled("0 = the generic face; N >= 1 a reproducible random one");
}

void PanelView::drawDevices() {
  const auto lines = link_.rig().status();
  if (lines.empty()) ImGui::TextDisabled("no device status (no --mapping or devices)");
  for (const auto& [key, value] : lines) ImGui::Text("%s: %s", key.c_str(), value.c_str());
}

}  // namespace facsrig
