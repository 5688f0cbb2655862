#include "runtime/run_options.hpp"

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <random>

#include "runtime/assets.hpp"
#include "core/log.hpp"

namespace facsrig::runtime {

void EngineOptions::add(CLI::App& app) {
  app.add_option("--seed", seed, "Seed for idle motion and any randomness (default: random, logged)");
  app.add_option("--tick-hz", tickHz, "Simulation tick rate in Hz, independent of the frame rate")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app.add_option("--log-level", logLevel, "error, warn, info or debug")
      ->check(CLI::IsMember({"error", "warn", "info", "debug"}))
      ->capture_default_str();
  app.add_option("--profile", profile, "Rig profile JSON (default: the bundled head's profile)");
  app.add_option("--default-speed", defaultSpeed, "Speed for requests that give none (fraction per 1/60 s)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
}

bool EngineOptions::applyLogLevel() const {
  auto level = core::logLevelByName(logLevel);
  if (!level) {
    std::cerr << "facsrig: --log-level: expected error, warn, info or debug\n";
    return false;
  }
  core::setLogLevel(*level);
  return true;
}

std::uint64_t EngineOptions::seedOrRandom() const {
  if (seed) return *seed;
  std::random_device rd;
  return (std::uint64_t(rd()) << 32) ^ rd();
}

std::variant<core::RigProfile, std::string> loadProfile(const std::string& spec) {
  if (!spec.empty()) {
    // Built-in names resolve to bundled files.
    if (spec.find('/') == std::string::npos && spec.find('.') == std::string::npos) {
      const std::string builtin = assetPath("profiles/" + spec + ".json");
      if (std::filesystem::exists(builtin)) return core::RigProfile::load(builtin);
      return "--profile " + spec + ": no such built-in profile (" + builtin + ")";
    }
    return core::RigProfile::load(spec);
  }
  const std::string def = assetPath("face/profile.json");
  if (!std::filesystem::exists(def)) {
    core::logInfo("no bundled face profile at " + def + "; every AU is accepted and drives nothing");
    return core::RigProfile::permissive();
  }
  return core::RigProfile::load(def);
}

}  // namespace facsrig::runtime
