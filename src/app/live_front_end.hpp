// The window of the live commands (`facsrig`, `facsrig play`): its options,
// loading the character, and the front end that RigSession runs on the main
// thread. Without a display, or with --headless, there is no front end.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <optional>
#include <string>

#include "model.hpp"
#include "rig_session.hpp"

namespace facsrig {

class LiveFrontEnd {
 public:
  void addOptions(CLI::App& app);
  // Loads and checks the character when a window is wanted and possible.
  // An exit code (message printed) when the user's model cannot be shown.
  std::optional<int> prepare(const RigRuntime& rig, const std::string& who);
  // The front end to run, or an empty function for headless runs; it stops
  // at `duration` seconds (0: never) or when `done` says so.
  RigSession::FrontEnd frontEnd(double duration, std::function<bool()> done = {});

 private:
  bool headless_ = false;
  std::string model_;  // empty: the bundled head
  std::string aa_ = "fxaa";
  std::string screenshot_;
  bool overlay_ = false;
  std::string size_ = "960x960";
  std::optional<model::Model> character_;
};

}  // namespace facsrig
