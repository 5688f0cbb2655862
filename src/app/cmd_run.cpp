// `facsrig` with no subcommand: the engine, the UDP API and every plug-in
// until interrupted, with the window where there is a display.
#include <CLI/CLI.hpp>
#include <memory>

#include "app/commands.hpp"
#include "app/live_front_end.hpp"
#include "runtime/rig_session.hpp"

namespace facsrig::app {
namespace {

struct RunSettings {
  runtime::RigSession session{"facsrig", runtime::makePlugins()};
  LiveFrontEnd window;
};

int runRig(RunSettings& s) {
  if (auto code = s.session.build()) return *code;
  if (auto code = s.window.prepare(s.session.rig(), "facsrig", s.session.engine().profile)) return *code;
  if (auto code = s.session.open()) return *code;
  s.session.run(s.window.frontEnd(s.session.duration()));
  return s.session.exitStatus();
}

}  // namespace

CommandRunner addRunCommand(CLI::App& app) {
  auto s = std::make_shared<RunSettings>();
  s->session.addOptions(app);
  s->window.addOptions(app);
  return [s] { return runRig(*s); };
}

}  // namespace facsrig::app
