#include "plugins/panel/file_browser.hpp"

#include <imgui.h>

#include <filesystem>

#include "plugins/panel/panel_view.hpp"

namespace facsrig::plugins::panel {

void FileBrowser::start(Purpose purpose, const std::string& directory) {
  purpose_ = purpose;
  active_ = true;
  enter(directory);
}

void FileBrowser::enter(const std::string& directory) {
  static const std::vector<std::string> kTimelines = {".csv", ".json"};
  FileListing next = listDirectory(directory, allFiles_ ? std::vector<std::string>{} : kTimelines);
  // An unreadable directory keeps the last good listing beside its message.
  if (!next.error.empty() && next.entries.empty() && !listing_.directory.empty() && listing_.directory != next.directory) {
    listing_.error = next.error;
    return;
  }
  listing_ = std::move(next);
}

std::optional<std::string> FileBrowser::draw(WidgetMap& widgets) {
  if (!active_) return std::nullopt;
  namespace fs = std::filesystem;
  std::optional<std::string> chosen;
  ImGui::PushID("browser");
  ImGui::TextWrapped("%s", listing_.directory.c_str());
  if (ImGui::Button("up")) enter(fs::path(listing_.directory).parent_path().string());
  widgets.noteLastItem("browser:up");
  ImGui::SameLine();
  if (ImGui::Checkbox("all files", &allFiles_)) enter(listing_.directory);
  widgets.noteLastItem("browser:all");
  ImGui::SameLine();
  if (purpose_ == Purpose::RecordInto) {
    if (ImGui::Button("record here")) chosen = listing_.directory;
    widgets.noteLastItem("browser:here");
    ImGui::SameLine();
  }
  if (ImGui::Button("cancel")) active_ = false;
  widgets.noteLastItem("browser:cancel");
  if (!listing_.error.empty()) ImGui::TextColored(ImVec4(1, 0.5f, 0.4f, 1), "%s", listing_.error.c_str());
  std::string enterInto;
  ImGui::BeginChild("entries", ImVec2(0, 180), true);
  for (const FileEntry& e : listing_.entries) {
    const bool pickable = e.directory || purpose_ == Purpose::Open;
    const std::string label = e.directory ? e.name + "/" : e.name;
    if (!pickable) {
      ImGui::TextDisabled("%s", label.c_str());
    } else if (ImGui::Selectable(label.c_str())) {
      if (e.directory) enterInto = (fs::path(listing_.directory) / e.name).string();
      else chosen = (fs::path(listing_.directory) / e.name).string();
    }
    widgets.noteLastItem("browser:entry:" + e.name);
    if (!e.directory) {
      ImGui::SameLine(ImGui::GetWindowWidth() - 90.0f);
      ImGui::TextDisabled("%8.1f kB", double(e.size) / 1024.0);
    }
  }
  if (listing_.entries.empty() && listing_.error.empty()) ImGui::TextDisabled(allFiles_ ? "(empty)" : "(no .csv or .json here)");
  if (listing_.truncated) ImGui::TextDisabled("... more than %zu entries; only the first are listed", kMaxListedEntries);
  ImGui::EndChild();
  ImGui::PopID();
  if (!enterInto.empty()) enter(enterInto);  // after drawing: the list is not changed under the loop
  if (chosen) active_ = false;
  return chosen;
}

}  // namespace facsrig::plugins::panel
