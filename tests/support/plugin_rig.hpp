// A plug-in attached to a started, quiet rig (no UDP API, no idle motion, a
// fixed seed), its options parsed as from a command line: what plug-in tests
// and the stream benchmarks start from.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <vector>

#include "runtime/plugin.hpp"
#include "runtime/rig_runtime.hpp"

namespace facsrig::test {

inline runtime::RuntimeOptions quietRuntimeOptions() {
  runtime::RuntimeOptions o;
  o.udp = false;
  o.idle = false;
  o.controller.seed = 1;
  return o;
}

// `args` without the program name; throws CLI::ParseError as the command line would.
inline void parsePluginOptions(runtime::Plugin& plugin, std::vector<std::string> args) {
  CLI::App app;
  plugin.addOptions(app);
  args.insert(args.begin(), "facsrig");
  std::vector<const char*> argv;
  for (auto& a : args) argv.push_back(a.c_str());
  app.parse(int(argv.size()), const_cast<char**>(argv.data()));
}

class PluginRig {
 public:
  explicit PluginRig(std::unique_ptr<runtime::Plugin> plugin) : plugin_(std::move(plugin)) {}
  PluginRig(const PluginRig&) = delete;
  PluginRig& operator=(const PluginRig&) = delete;
  ~PluginRig() { stop(); }

  // Parses, attaches and starts; false with the attach error.
  bool start(const std::vector<std::string>& args, std::string* error) {
    parsePluginOptions(*plugin_, args);
    rig_ = std::make_unique<runtime::RigRuntime>(quietRuntimeOptions(), core::RigProfile::permissive());
    if (!plugin_->attach(*rig_, error)) return false;
    rig_->start();
    started_ = true;
    return true;
  }
  void stop() {
    if (started_) rig_->stop();
    if (rig_) plugin_->detach();
    started_ = false;
    rig_.reset();
  }
  runtime::RigRuntime& rig() { return *rig_; }
  bool running() const { return started_; }

 private:
  std::unique_ptr<runtime::Plugin> plugin_;
  std::unique_ptr<runtime::RigRuntime> rig_;
  bool started_ = false;
};

}  // namespace facsrig::test
