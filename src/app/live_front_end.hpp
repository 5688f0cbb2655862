// The window of the live commands (`facsrig`, `facsrig play`): its options,
// loading the character, and the front end that RigSession runs on the main
// thread. Without a display, or with --headless, there is no front end.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "app/appearance_options.hpp"
#include "model/model.hpp"
#include "runtime/cli_fwd.hpp"
#include "runtime/rig_session.hpp"

namespace facsrig::app {

class LiveFrontEnd {
 public:
  void addOptions(CLI::App& app);
  // Loads and checks the character when a window is wanted and possible.
  // An exit code (message printed) when the user's model cannot be shown;
  // `profileSpec` is --profile as given (a generic one drives what is there).
  // The identity, skin and eye options apply here, and the API gains the
  // commands that change them live (applied by the window between frames).
  std::optional<int> prepare(runtime::RigRuntime& rig, const std::string& who, const std::string& profileSpec);
  // The front end to run, or an empty function for headless runs; it stops
  // at `duration` seconds (0: never) or when `done` says so.
  runtime::RigSession::FrontEnd frontEnd(double duration, std::function<bool()> done = {});

 private:
  bool headless_ = false;
  std::string model_;  // empty: the bundled head
  std::string aa_ = "fxaa";
  std::string renderScale_ = "1";  // or "auto"
  std::string screenshot_;
  bool overlay_ = false;
  std::string size_ = "960x960";
  AppearanceOptions appearanceOptions_;
  render::AppearanceRuntime appearance_;
  std::optional<model::Model> character_;
};

}  // namespace facsrig::app
