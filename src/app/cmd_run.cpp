// `facsrig` with no subcommand: the engine and the UDP API until interrupted.
#include <csignal>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "log.hpp"
#include "rig_runtime.hpp"
#include "run_extension.hpp"
#include "run_options.hpp"

namespace facsrig {
namespace {

struct RunSettings {
  EngineOptions engine;
  std::string listen = "127.0.0.1:5000";
  bool noIdle = false;
  bool headless = false;
  double duration = 0.0;  // s; 0 = until interrupted
  std::vector<std::unique_ptr<RunExtension>> extensions;
};

int runRig(RunSettings& s) {
  if (!s.engine.applyLogLevel()) return 2;
  std::string error;
  auto endpoint = parseEndpoint(s.listen, &error);
  if (!endpoint) {
    std::cerr << "facsrig: --listen " << s.listen << ": " << error << "\n";
    return 2;
  }
  auto profile = loadProfile(s.engine.profile);
  if (auto* err = std::get_if<std::string>(&profile)) {
    std::cerr << "facsrig: " << *err << "\n";
    return 1;
  }
  RuntimeOptions o;
  o.controller.tickHz = s.engine.tickHz;
  o.controller.seed = s.engine.seedOrRandom();
  o.controller.defaultSpeed = s.engine.defaultSpeed;
  o.listen = *endpoint;
  o.idle = !s.noIdle;

  // Signals are taken synchronously by this thread (sigwait), so the
  // simulation thread never sees them.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  RigRuntime rig(o, std::move(std::get<RigProfile>(profile)));
  if (!rig.open(&error)) {
    std::cerr << "facsrig: " << error << "\n";
    return 1;
  }
  for (auto& e : s.extensions) {
    if (!e->attach(rig, &error)) {
      std::cerr << "facsrig: " << error << "\n";
      return 1;
    }
  }
  logInfo("engine: " + std::to_string(o.controller.tickHz) + " Hz, seed " + std::to_string(o.controller.seed) +
          ", profile " + rig.profile().source() + (s.noIdle ? ", idle motion off" : ""));
  rig.start();
  logInfo("running headless; Ctrl-C stops");
  if (s.duration > 0.0) {
    timespec ts{time_t(s.duration), long((s.duration - double(time_t(s.duration))) * 1e9)};
    while (sigtimedwait(&signals, nullptr, &ts) < 0 && errno == EINTR) {}
  } else {
    int sig = 0;
    sigwait(&signals, &sig);
  }
  rig.stop();
  for (auto& e : s.extensions) e->detach();
  const ApiStats st = rig.apiStats();
  logInfo("stopped after " + std::to_string(rig.latest().tick) + " ticks; datagrams " + std::to_string(st.datagrams) +
          " (OpenFACS applied " + std::to_string(st.legacyApplied) + ", rejected " + std::to_string(st.legacyRejected) +
          "; commands ok " + std::to_string(st.commandsOk) + ", failed " + std::to_string(st.commandsFailed) + ")");
  return 0;
}

}  // namespace

CommandRunner addRunCommand(CLI::App& app) {
  auto s = std::make_shared<RunSettings>();
  s->engine.add(app);
  app.add_option("--listen", s->listen, "UDP address for the JSON API (HOST:PORT); non-loopback is logged")
      ->capture_default_str();
  app.add_flag("--no-idle", s->noIdle, "Start with idle motion (blinks, mouth, eyelids, neck) off");
  app.add_flag("--headless", s->headless, "No window (until the renderer exists every run is headless)");
  app.add_option("--duration", s->duration, "Stop after this many seconds (0: run until interrupted)")
      ->check(CLI::NonNegativeNumber);
  s->extensions = makeRunExtensions();
  for (auto& e : s->extensions) e->addOptions(app);
  return [s] { return runRig(*s); };
}

}  // namespace facsrig
