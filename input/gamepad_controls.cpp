#include "input/gamepad_controls.hpp"

#include <algorithm>
#include <array>

namespace facsrig::input {
namespace {
constexpr std::array<std::string_view, 6> kAxes{"leftx", "lefty", "rightx", "righty", "lefttrigger", "righttrigger"};
constexpr std::array<std::string_view, 21> kButtons{
    "a",      "b",      "x",     "y",       "back",    "guide",  "start",   "leftstick",
    "rightstick", "leftshoulder", "rightshoulder", "dpup", "dpdown", "dpleft", "dpright",
    "misc1",  "paddle1", "paddle2", "paddle3", "paddle4", "touchpad"};
}  // namespace

std::span<const std::string_view> gamepadAxes() { return kAxes; }
std::span<const std::string_view> gamepadButtons() { return kButtons; }

bool isGamepadControl(std::string_view name) {
  return std::find(kAxes.begin(), kAxes.end(), name) != kAxes.end() ||
         std::find(kButtons.begin(), kButtons.end(), name) != kButtons.end();
}

ControlShape gamepadControlShape(std::string_view name) {
  if (name == "lefttrigger" || name == "righttrigger") return ControlShape::Unipolar;
  if (std::find(kAxes.begin(), kAxes.end(), name) != kAxes.end()) return ControlShape::Bipolar;
  return ControlShape::Button;
}

}  // namespace facsrig::input
