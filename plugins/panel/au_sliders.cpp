// The AU sliders: one per channel in FACS order, grouped by face region, the
// FACS name beside the number, 0-5 with the A-E levels marked, lateral AUs
// linked (one slider for both sides) until split, and the current value (after
// dynamics) drawn as a marker on the target's slider.
#include <imgui.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "core/au_catalog.hpp"
#include "core/intensity.hpp"
#include "plugins/panel/panel_view.hpp"

namespace facsrig::plugins::panel {
namespace {

enum class Group { UpperFace, LowerFace, Lips, Eyes, Head, Gaze };
constexpr std::array<const char*, 6> kGroupNames{"Upper face", "Lower face", "Lips", "Eyes", "Head", "Gaze"};

// The catalog's regions, with the lips split from the lower face and the lid
// AUs 5 and 7 shown with the other eyelid AUs.
Group groupOf(const core::AuInfo& au) {
  switch (au.region) {
    case core::AuRegion::UpperFace: return au.code == 5 || au.code == 7 ? Group::Eyes : Group::UpperFace;
    case core::AuRegion::Eyelids: return Group::Eyes;
    case core::AuRegion::Head: return Group::Head;
    case core::AuRegion::Eyes: return Group::Gaze;
    case core::AuRegion::LowerFace: break;
  }
  static constexpr std::array kLips{12, 13, 14, 15, 16, 18, 20, 22, 23, 24, 25, 28};
  return std::find(kLips.begin(), kLips.end(), au.code) != kLips.end() ? Group::Lips : Group::LowerFace;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = char(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// "au12", "12", "lip corner" and "puller" all find AU12.
bool matches(const core::AuInfo& au, const std::string& search) {
  if (search.empty()) return true;
  const std::string s = lower(search), code = std::to_string(au.code);
  return ("au" + code).find(s) == 0 || code == s || lower(au.name).find(s) != std::string::npos;
}

std::vector<core::ChannelId> channelsOf(int code, core::Side side) {
  std::vector<core::ChannelId> out;
  for (const core::Channel& c : core::channels())
    if (c.code == code && (side == core::Side::Both || c.side == side)) out.push_back(c.id);
  return out;
}

double mean(const std::vector<double>& values, const std::vector<core::ChannelId>& ids) {
  double sum = 0.0;
  for (core::ChannelId id : ids) sum += values[id];
  return ids.empty() ? 0.0 : sum / double(ids.size());
}

// A-E ticks on the slider frame and the current value as an orange bar.
void markSlider(double current) {
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const float pad = ImGui::GetStyle().GrabMinSize * 0.5f + 2.0f;
  auto xOf = [&](double v) { return a.x + pad + float(v / 5.0) * (b.x - a.x - 2 * pad); };
  for (int level = 1; level <= 5; ++level)
    dl->AddLine(ImVec2(xOf(level), b.y - 4), ImVec2(xOf(level), b.y), IM_COL32(200, 200, 200, 140));
  const float x = xOf(std::clamp(current, 0.0, 5.0));
  dl->AddRectFilled(ImVec2(x - 1.5f, a.y + 1), ImVec2(x + 1.5f, b.y - 1), IM_COL32(255, 150, 40, 230));
}

}  // namespace

void PanelView::sendTargets(const std::vector<core::ChannelId>& ids, double value) {
  nlohmann::json aus = nlohmann::json::object();
  for (core::ChannelId id : ids) aus[core::channel(id).name] = std::round(value * 1000.0) / 1000.0;
  nlohmann::json cmd{{"cmd", "set"}, {"aus", aus}, {"merge", true}};
  if (style_.speed > 0.0f) cmd["speed"] = style_.speed;
  link_.send(cmd);
}

bool PanelView::drawChannelSlider(const std::string& id, const std::string& label, const std::vector<core::ChannelId>& ids,
                                  const core::FaceState& face) {
  float v = float(mean(face.target, ids));
  char format[32];
  const std::string letter = core::intensityLetter(v);
  std::snprintf(format, sizeof format, "%s %%.2f %s", label.c_str(), letter.empty() ? "" : letter.c_str());
  ImGui::SetNextItemWidth(std::max(60.0f, ImGui::GetContentRegionAvail().x - 2.6f * ImGui::GetFontSize()));
  const bool changed = ImGui::SliderFloat(("##" + id).c_str(), &v, 0.0f, 5.0f, format, ImGuiSliderFlags_AlwaysClamp);
  widgets_.noteLastItem(id);
  markSlider(mean(face.current, ids));
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("%s target %.2f, current %.2f", id.c_str(), mean(face.target, ids), mean(face.current, ids));
  if (changed) sendTargets(ids, v);
  return changed;
}

// One line per AU: number, FACS name, slider, L/R; a split AU gets a second
// line for its right side.
void PanelView::drawAuRow(const core::AuInfo& au, const core::FaceState& face) {
  const std::string name = "AU" + std::to_string(au.code);
  const float x0 = ImGui::GetCursorPosX(), em = ImGui::GetFontSize();
  ImGui::PushID(au.code);
  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted(name.c_str());
  ImGui::SameLine(x0 + 3.0f * em);
  ImGui::TextDisabled("%.*s", int(std::min<std::size_t>(au.name.size(), 17)), au.name.data());
  ImGui::SameLine(x0 + 12.5f * em);
  bool& split = split_[au.code];
  if (au.lateral && split) {
    drawChannelSlider(name + "L", "L", channelsOf(au.code, core::Side::Left), face);
  } else {
    drawChannelSlider(name, "", channelsOf(au.code, core::Side::Both), face);
  }
  if (au.lateral) {
    ImGui::SameLine();
    if (ImGui::SmallButton(split ? "link" : "L/R")) split = !split;
    widgets_.noteLastItem(name + ":split");
  }
  if (au.lateral && split) {
    ImGui::SetCursorPosX(x0 + 12.5f * em);
    drawChannelSlider(name + "R", "R", channelsOf(au.code, core::Side::Right), face);
  }
  ImGui::PopID();
}

void PanelView::drawAuSliders(const core::FaceState& face) {
  ImGui::SetNextItemWidth(-30.0f);
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%s", search_.c_str());
  if (ImGui::InputTextWithHint("##search", "search: AU12, lip, brow...", buffer, sizeof buffer)) search_ = buffer;
  widgets_.noteLastItem("search");
  ImGui::SameLine();
  if (ImGui::SmallButton("x")) search_.clear();
  widgets_.noteLastItem("search:clear");
  ImGui::TextDisabled("orange: current value; A-E ticks: FACS levels");
  // The groups' own ID scope: the "Head" group must not share its open state
  // with the panel's "Head" (identity) section.
  ImGui::PushID("au groups");
  for (std::size_t g = 0; g < kGroupNames.size(); ++g) {
    bool any = false;
    for (const core::AuInfo& au : core::auCatalog()) any = any || (groupOf(au) == Group(g) && matches(au, search_));
    if (!any) continue;
    ImGui::SetNextItemOpen(true, ImGuiCond_Once);
    if (!ImGui::TreeNode(kGroupNames[g])) continue;
    for (const core::AuInfo& au : core::auCatalog())
      if (groupOf(au) == Group(g) && matches(au, search_)) drawAuRow(au, face);
    ImGui::TreePop();
  }
  ImGui::PopID();
}

}  // namespace facsrig::plugins::panel
