// A plug-in: one input or output of the live rig (devices, the recorder,
// streams, speech, ...). Each lives in its own folder under plugins/, is one
// CMake target and is listed once in plugins/plugin_table.cpp; `facsrig` and
// `facsrig play` know only this interface. Copy plugins/template/ to start one.
//
// Life of a plug-in, all on the main thread:
//   addOptions()  while the command line is being declared;
//   attach()      after parsing, before the simulation thread starts: register
//                 a source name, add tick hooks (inputs, run before each tick),
//                 frame observers (outputs, run after each tick's state is
//                 published), API commands and status lines;
//   detach()      after the simulation thread has stopped: close, summarise.
// Hooks and observers run on the simulation thread and must not block it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "runtime/cli_fwd.hpp"

namespace facsrig::runtime {

class RigRuntime;

class Plugin {
 public:
  virtual ~Plugin() = default;
  virtual void addOptions(CLI::App& app) = 0;
  // Return false with a message in *error to refuse to start (bad option, file).
  virtual bool attach(RigRuntime& rig, std::string* error) = 0;
  virtual void detach() {}
  // Non-zero when the feature failed while running (a recording that could
  // not be written): the command exits with the largest status.
  virtual int exitStatus() const { return 0; }
};

// Every plug-in compiled into this binary, in the order they attach
// (defined by the table, plugins/plugin_table.cpp, target facsrig_plugins).
std::vector<std::unique_ptr<Plugin>> makePlugins();

}  // namespace facsrig::runtime
