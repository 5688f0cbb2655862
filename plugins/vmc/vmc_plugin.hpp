// The VMC protocol (OSC over UDP, as VSeeFace, Warudo, VNyan and EVMC4U
// speak it). `--vmc-in HOST:PORT` (usually 39539): /VMC/Ext/Blend/Val pairs
// (ARKit "perfect sync" names and VRM presets) applied on /VMC/Ext/Blend/Apply,
// the Head bone of /VMC/Ext/Bone/Pos as AU51-56. `--vmc-out HOST:PORT`: the
// face as ARKit blend shapes plus the head bone, one bundle every tick.
// docs/streams.md.
#pragma once

#include "runtime/plugin.hpp"

namespace facsrig::plugins::vmc {
std::unique_ptr<runtime::Plugin> makeVmcPlugin();
}
