// Expression presets: the EMFACS-7 prototypes (Friesen & Ekman 1983) and
// OpenFACS's demo presets. A preset lists AU levels at full intensity; a
// request's intensity i (0-5, default 5) scales every level by i / 5.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/au_controller.hpp"

namespace facsrig::core {

struct Preset {
  std::string_view name;
  std::string_view description;
  std::vector<std::pair<std::string_view, double>> aus;  // AU key -> level at intensity 5
  std::optional<double> speed;                           // the source's own speed, if it gives one
};

std::span<const Preset> presets();
const Preset* findPreset(std::string_view name);
// The channel values of a preset at intensity 0-5.
std::vector<AuValue> presetValues(const Preset& p, double intensity = 5.0);

}  // namespace facsrig::core
