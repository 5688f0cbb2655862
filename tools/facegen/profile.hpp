#pragma once
#include <nlohmann/json.hpp>

namespace facegen {
// The rig profile (docs/profile-format.md) for the generated head.
nlohmann::json makeProfile();
}  // namespace facegen
