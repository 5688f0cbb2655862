// The facsrig command's jobs. Each lives in its own cmd_*.cpp: a function
// that adds its options (or subcommand) to the CLI and returns what runs it.
// main.cpp only dispatches, so a new subcommand is a new file and one line.
#pragma once

#include <functional>

#include "runtime/cli_fwd.hpp"

namespace facsrig::app {

using CommandRunner = std::function<int()>;

struct CommandEntry {
  CLI::App* sub;  // the subcommand (parsed when *sub is true)
  CommandRunner run;
};

// The default job, with no subcommand: the live rig (engine + API).
CommandRunner addRunCommand(CLI::App& app);
// `facsrig devices` and `facsrig hid-learn VID:PID`: devices and mapping your own hardware.
CommandEntry addDevicesCommand(CLI::App& app);
CommandEntry addHidLearnCommand(CLI::App& app);

// Subcommands (cmd_render.cpp, cmd_inspect.cpp, cmd_bench.cpp).
CommandEntry addRenderCommand(CLI::App& app);
CommandEntry addInspectCommand(CLI::App& app);
CommandEntry addBenchCommand(CLI::App& app);
// Scripted sessions (src/session): `facsrig play`, `facsrig heatmap`.
CommandEntry addPlayCommand(CLI::App& app);
CommandEntry addHeatmapCommand(CLI::App& app);
// `facsrig check FILE...`: validates files with the messages the commands give.
CommandEntry addCheckCommand(CLI::App& app);

}  // namespace facsrig::app
