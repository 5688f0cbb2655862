// What `facsrig render`, `bench` and the window share: loading the model and
// profile named on the command line and checking them against each other.
#pragma once

#include <memory>
#include <string>
#include <variant>

#include "model/model.hpp"
#include "core/rig_profile.hpp"

namespace facsrig::app {

// --model FILE (default: the bundled head).
std::string defaultModelPath();

struct LoadedCharacter {
  model::Model model;
  core::RigProfile profile;
};

// Loads the model and the profile (--profile spec; empty: the bundled
// head's). Errors name the file and the place.
std::variant<LoadedCharacter, std::string> loadCharacter(const std::string& modelPath, const std::string& profileSpec);

}  // namespace facsrig::app
