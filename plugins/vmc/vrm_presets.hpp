// VRM blend shape presets (VRM 0.x: Joy, Angry, Sorrow, Fun, A, I, U, E, O,
// Blink, Blink_L, Blink_R; VRM 1.0: happy, angry, sad, relaxed, surprised, aa,
// ih, ou, ee, oh, blink, blinkLeft, blinkRight) as AU levels at weight 1.
#pragma once

#include <string_view>
#include <vector>

#include "core/au_controller.hpp"

namespace facsrig::plugins::vmc {

// The AU channels and their levels (0-5) at weight 1, or nullptr for a name
// that is no VRM preset. Case-insensitive.
const std::vector<core::AuValue>* vrmPreset(std::string_view name);

}  // namespace facsrig::plugins::vmc
