// SDL's standard game controller control names (SDL_GameControllerGetStringFor*),
// so mapping files written for one pad work on every pad SDL knows.
#pragma once

#include <span>
#include <string_view>

namespace facsrig::input {

enum class ControlShape : unsigned char { Bipolar, Unipolar, Button };

// leftx lefty rightx righty lefttrigger righttrigger
std::span<const std::string_view> gamepadAxes();
// a b x y back guide start leftstick rightstick leftshoulder rightshoulder
// dpup dpdown dpleft dpright misc1 paddle1..paddle4 touchpad
std::span<const std::string_view> gamepadButtons();
bool isGamepadControl(std::string_view name);
// Sticks are -1..1, triggers 0..1, buttons 0/1.
ControlShape gamepadControlShape(std::string_view name);

}  // namespace facsrig::input
