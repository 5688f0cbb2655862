// Options shared by the live rig and subcommands that drive the engine.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "core/rig_profile.hpp"
#include "runtime/cli_fwd.hpp"

namespace facsrig::runtime {

struct EngineOptions {
  std::optional<std::uint64_t> seed;
  int tickHz = 60;
  std::string logLevel = "info";
  std::string profile;  // path or built-in name; empty: the default head's
  double defaultSpeed = 0.1;

  void add(CLI::App& app);
  // Applies --log-level; false (with a message printed) on a bad value.
  bool applyLogLevel() const;
  std::uint64_t seedOrRandom() const;
};

// Loads --profile (a path; empty = the bundled default head's profile). A
// missing default head falls back to a permissive profile with a note.
std::variant<core::RigProfile, std::string> loadProfile(const std::string& spec);

}  // namespace facsrig::runtime
