// `facsrig` with no subcommand: the engine and the UDP API until interrupted.
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "gltf_loader.hpp"
#include "live_window.hpp"
#include "log.hpp"
#include "pose_binding.hpp"
#include "render_setup.hpp"
#include "sdl_window.hpp"
#include "rig_runtime.hpp"
#include "run_extension.hpp"
#include "run_options.hpp"
#include "stop_signals.hpp"

namespace facsrig {
namespace {

struct RunSettings {
  EngineOptions engine;
  std::string listen = "127.0.0.1:5000";
  bool noIdle = false;
  bool headless = false;
  double duration = 0.0;  // s; 0 = until interrupted
  std::string model;      // the window's character (default: the bundled head)
  std::string aa = "fxaa";
  std::string screenshot;
  bool overlay = false;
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
  const sigset_t signals = blockStopSignals();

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
  // The window, when a display is there and it is wanted; it runs on this
  // (the main) thread while the simulation ticks on its own.
  std::optional<model::Model> character;
  if (!s.headless && (render::displayAvailable() || std::getenv("SDL_VIDEODRIVER"))) {
    const std::string path = s.model.empty() ? defaultModelPath() : s.model;
    auto m = model::loadModel(path);
    if (auto* e = std::get_if<std::string>(&m)) {
      if (!s.model.empty() || std::filesystem::exists(path)) {
        std::cerr << "facsrig: " << *e << "\n";
        return 1;
      }
      logInfo("no bundled head at " + path + "; running headless");
    } else {
      character = std::move(std::get<model::Model>(m));
      const render::PoseBinding binding(*character, rig.profile());
      if (!binding.problems().empty()) {
        for (const auto& p : binding.problems()) std::cerr << "facsrig: " << p << "\n";
        return 1;
      }
    }
  }
  rig.start();
  bool windowed = false;
  if (character) {
    WindowSettings ws{&*character, s.aa, s.duration, s.screenshot, s.overlay};
    if (runLiveWindow(rig, ws, signals, &error)) windowed = true;
    else logWarn(error + "; running headless");
  }
  if (!windowed) {
    logInfo("running headless; Ctrl-C stops");
    if (s.duration > 0.0) {
      timespec ts{time_t(s.duration), long((s.duration - double(time_t(s.duration))) * 1e9)};
      while (sigtimedwait(&signals, nullptr, &ts) < 0 && errno == EINTR) {}
    } else {
      int sig = 0;
      sigwait(&signals, &sig);
    }
  }
  rig.stop();
  int status = 0;
  for (auto& e : s.extensions) {
    e->detach();
    status = std::max(status, e->exitStatus());
  }
  const ApiStats st = rig.apiStats();
  logInfo("stopped after " + std::to_string(rig.latest().tick) + " ticks; datagrams " + std::to_string(st.datagrams) +
          " (OpenFACS applied " + std::to_string(st.legacyApplied) + ", rejected " + std::to_string(st.legacyRejected) +
          "; commands ok " + std::to_string(st.commandsOk) + ", failed " + std::to_string(st.commandsFailed) + ")");
  return status;
}

}  // namespace

CommandRunner addRunCommand(CLI::App& app) {
  auto s = std::make_shared<RunSettings>();
  s->engine.add(app);
  app.add_option("--listen", s->listen, "UDP address for the JSON API (HOST:PORT); non-loopback is logged")
      ->capture_default_str();
  app.add_flag("--no-idle", s->noIdle, "Start with idle motion (blinks, mouth, eyelids, neck) off");
  app.add_flag("--headless", s->headless, "No window even when a display is available");
  app.add_option("--model", s->model, "The window's glTF character (default: the bundled head)");
  app.add_option("--aa", s->aa, "Window antialiasing: none, fxaa or msaa")
      ->check(CLI::IsMember({"none", "fxaa", "msaa"}))
      ->capture_default_str();
  app.add_flag("--overlay", s->overlay, "Start with the overlay (H) shown");
  app.add_option("--screenshot", s->screenshot, "Write the window's last frame to this PNG on exit");
  app.add_option("--duration", s->duration, "Stop after this many seconds (0: run until interrupted)")
      ->check(CLI::NonNegativeNumber);
  s->extensions = makeRunExtensions();
  for (auto& e : s->extensions) e->addOptions(app);
  return [s] { return runRig(*s); };
}

}  // namespace facsrig
