// Expressions: the presets with an intensity, the dynamics of the next
// change (speed, or a timed onset/apex/offset envelope), idle motion, freeze
// and reset - each one API command sent as the panel.
#include <imgui.h>
#include <nlohmann/json.hpp>

#include <string>

#include "core/idle_motion.hpp"
#include "plugins/panel/panel_view.hpp"
#include "core/presets.hpp"

namespace facsrig::plugins::panel {

void PanelView::drawExpressions(const core::FaceState& face) {
  ImGui::SliderFloat("intensity", &style_.intensity, 0.0f, 5.0f, "%.1f");
  widgets_.noteLastItem("intensity");
  ImGui::Checkbox("envelope", &style_.envelope);
  if (style_.envelope) {
    ImGui::DragFloat("onset s", &style_.onset, 0.02f, 0.0f, 60.0f, "%.2f");
    ImGui::DragFloat("apex s", &style_.apex, 0.02f, -1.0f, 60.0f, style_.apex < 0 ? "hold" : "%.2f");
    ImGui::DragFloat("offset s", &style_.offset, 0.02f, 0.0f, 60.0f, "%.2f");
  } else {
    ImGui::SliderFloat("speed", &style_.speed, 0.0f, 1.0f, style_.speed > 0 ? "%.3f /tick" : "engine default");
  }
  const float avail = ImGui::GetContentRegionAvail().x;
  float x = 0.0f;
  for (const core::Preset& p : core::presets()) {
    const std::string name(p.name);
    const float w = ImGui::CalcTextSize(name.c_str()).x + ImGui::GetStyle().FramePadding.x * 2;
    if (x > 0.0f && x + w < avail) ImGui::SameLine();
    else x = 0.0f;
    if (ImGui::Button(name.c_str())) {
      nlohmann::json cmd{{"cmd", "preset"}, {"name", name}, {"intensity", style_.intensity}};
      if (style_.envelope) {
        cmd["onset"] = style_.onset;
        cmd["apex"] = style_.apex < 0 ? -1.0 : style_.apex;
        cmd["offset"] = style_.offset;
        cmd["merge"] = false;  // a preset is the whole expression
        if (style_.apex < 0) cmd.erase("apex");
      } else if (style_.speed > 0.0f) {
        cmd["speed"] = style_.speed;
      }
      link_.send(cmd);
    }
    widgets_.noteLastItem("preset:" + name);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%.*s", int(p.description.size()), p.description.data());
    x += w + ImGui::GetStyle().ItemSpacing.x;
  }
  ImGui::Separator();
  ImGui::TextUnformatted("idle");
  for (std::size_t b = 0; b < core::kIdleBehaviourCount; ++b) {
    const std::string name(idleBehaviourName(core::IdleBehaviour(b)));
    bool on = face.idleEnabled[b];
    ImGui::SameLine();
    if (ImGui::Checkbox(name.c_str(), &on)) link_.send({{"cmd", "idle"}, {name, on}});
    widgets_.noteLastItem("idle:" + name);
  }
  if (ImGui::Checkbox("freeze", &frozen_)) link_.send({{"cmd", "freeze"}, {"on", frozen_}});
  widgets_.noteLastItem("freeze");
  ImGui::SameLine();
  if (ImGui::Button("reset")) {
    nlohmann::json cmd{{"cmd", "reset"}};
    if (style_.speed > 0.0f) cmd["speed"] = style_.speed;
    link_.send(cmd);
  }
  widgets_.noteLastItem("reset");
}

}  // namespace facsrig::plugins::panel
