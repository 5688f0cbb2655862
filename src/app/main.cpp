// facsrig: FACS-based face animation rig. Dispatches to the job asked for.
#include <malloc.h>

#include <CLI/CLI.hpp>
#include <iostream>
#include <vector>

#include "render/rasteriser_threads.hpp"
#include "runtime/assets.hpp"
#include "app/commands.hpp"
#include "app/help_text.hpp"

int main(int argc, char** argv) {
  // glibc heap trimming halves llvmpipe throughput (page faults from brk).
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  mallopt(M_TOP_PAD, 64 << 20);
  facsrig::render::chooseRasteriserThreads();  // before any thread could call getenv

  CLI::App app{"facsrig " FACSRIG_VERSION ": FACS Action Unit face rig with an OpenFACS-compatible UDP API", "facsrig"};
  // Says where the data comes from, so an install is easy to check.
  app.set_version_flag("--version", [] { return "facsrig " FACSRIG_VERSION "\n" + facsrig::runtime::dataLocationReport(); });
  app.require_subcommand(0, 1);
  const facsrig::app::CommandRunner runRig = facsrig::app::addRunCommand(app);
  std::vector<facsrig::app::CommandEntry> subcommands;
  // Subcommands register here (render, inspect, devices, play, ...).
  subcommands.push_back(facsrig::app::addRenderCommand(app));
  subcommands.push_back(facsrig::app::addInspectCommand(app));
  subcommands.push_back(facsrig::app::addBenchCommand(app));
  subcommands.push_back(facsrig::app::addPlayCommand(app));
  subcommands.push_back(facsrig::app::addHeatmapCommand(app));
  subcommands.push_back(facsrig::app::addDevicesCommand(app));
  subcommands.push_back(facsrig::app::addHidLearnCommand(app));
  subcommands.push_back(facsrig::app::addCheckCommand(app));
  facsrig::app::addHelpFooters(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  for (auto& c : subcommands)
    if (*c.sub) return c.run();
  return runRig();
}
