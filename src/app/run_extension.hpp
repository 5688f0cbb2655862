// Features that plug into the live rig (`facsrig` with no subcommand):
// devices, the window, the recorder, timelines. Each adds its options and,
// once the runtime exists, its hooks; cmd_run.cpp knows only this interface.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <vector>

namespace facsrig {

class RigRuntime;

class RunExtension {
 public:
  virtual ~RunExtension() = default;
  virtual void addOptions(CLI::App& app) = 0;
  // Called before the simulation thread starts: add tick hooks, API commands,
  // observers. Return false with a message to refuse to start.
  virtual bool attach(RigRuntime& rig, std::string* error) = 0;
  // Called after the simulation thread has stopped.
  virtual void detach() {}
  // Non-zero when the feature failed (a recording that could not be written).
  virtual int exitStatus() const { return 0; }
};

// The extensions compiled into this binary, in the order they attach.
// Each feature adds one line to run_extensions.cpp.
std::vector<std::unique_ptr<RunExtension>> makeRunExtensions();

}  // namespace facsrig
