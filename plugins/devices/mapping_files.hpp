// Where shipped mapping files live and how the rig's mapping set is built:
// the user's --mapping files first, then the shipped default gamepad map
// (so any pad works out of the box, and a user's map for a pad wins).
#pragma once

#include <string>
#include <vector>

#include "input/mapping.hpp"

namespace facsrig::plugins::devices {

// $FACSRIG_MAPPINGS, else <prefix>/share/facsrig/mappings, else the build tree's (assets.hpp).
std::string mappingsDir();
inline constexpr const char* kDefaultGamepadMapping = "alfred-gamepad.json";

// Loads every file (all or nothing); false with the first error.
bool loadMappingSet(const std::vector<std::string>& files, bool withDefault, std::vector<input::Mapping>& out, std::string* error);

}  // namespace facsrig::plugins::devices
