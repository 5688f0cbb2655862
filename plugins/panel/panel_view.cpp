#include "panel_view.hpp"

#include <imgui.h>

#include <chrono>
#include <ctime>
#include <filesystem>

#include "rig_runtime.hpp"
#include "window_front_end.hpp"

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
  if (ImGui::CollapsingHeader("Head")) {
    // The identity, skin tone (1-10) and iris pickers go here when the new
    // head lands (branch `face`: --identity, --skin, --eyes and its API command).
    ImGui::TextWrapped("Identity, skin tone and iris colour pickers come with the new head.");
  }
  if (ImGui::CollapsingHeader("Devices", ImGuiTreeNodeFlags_DefaultOpen)) drawDevices();
  const float used = ImGui::GetWindowWidth();
  ImGui::End();
  return used;
}

void PanelView::drawDevices() {
  const auto lines = link_.rig().status();
  if (lines.empty()) ImGui::TextDisabled("no device status (no --mapping or devices)");
  for (const auto& [key, value] : lines) ImGui::Text("%s: %s", key.c_str(), value.c_str());
}

}  // namespace facsrig
