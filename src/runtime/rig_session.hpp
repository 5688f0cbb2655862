// Starting and stopping a live rig, shared by `facsrig` and `facsrig play`:
// the engine options, --listen, --no-idle and every plug-in's options; the
// endpoint and profile; the stop signals; attach, run, stop, detach.
//
//   RigSession session("facsrig play", makePlugins());
//   session.addOptions(app);                 // before parsing
//   if (auto code = session.build()) return *code;
//   ... session.rig(): add a timeline hook, check the profile ...
//   if (auto code = session.open()) return *code;
//   return session.run(frontEnd, done);
#pragma once

#include <csignal>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "runtime/plugin.hpp"
#include "runtime/rig_runtime.hpp"
#include "runtime/run_options.hpp"

namespace facsrig::runtime {

class RigSession {
 public:
  // `who` starts every message ("facsrig", "facsrig play"); `plugins` are
  // the ones to offer and attach (the app passes makePlugins(), the table).
  RigSession(std::string who, std::vector<std::unique_ptr<Plugin>> plugins);
  ~RigSession();

  void addOptions(CLI::App& app);
  // After parsing: log level, endpoint, profile, signals, the runtime. An exit
  // code (message printed) on failure.
  std::optional<int> build();
  // Binds the API socket and attaches every plug-in.
  std::optional<int> open();

  // What runs on the main thread while the rig ticks (the window). It returns
  // false with a message when it cannot run; the session then runs headless.
  using FrontEnd = std::function<bool(RigRuntime&, const sigset_t& signals, std::string* error)>;
  // Starts the simulation, runs the front end (if any) or waits for a stop
  // signal, --duration or `done`, then stops and detaches. Returns true when
  // it ended by a signal.
  bool run(const FrontEnd& frontEnd, const std::function<bool()>& done = {});

  RigRuntime& rig() { return *rig_; }
  const EngineOptions& engine() const { return engine_; }
  double duration() const { return duration_; }
  bool idle() const { return !noIdle_; }
  const std::string& who() const { return who_; }
  // The signals that stop the rig, blocked on every thread (taken by sigwait).
  static const sigset_t& stopSignals();
  // After run(): the largest plug-in exit status (1: a recording failed).
  int exitStatus() const { return exitStatus_; }

 private:
  std::string who_;
  EngineOptions engine_;
  std::string listen_ = "127.0.0.1:5000";
  bool noIdle_ = false;
  double duration_ = 0.0;
  std::vector<std::unique_ptr<Plugin>> plugins_;
  std::unique_ptr<RigRuntime> rig_;
  bool attached_ = false;
  int exitStatus_ = 0;
};

}  // namespace facsrig::runtime
