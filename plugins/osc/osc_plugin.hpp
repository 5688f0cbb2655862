// OSC in and out (liblo's wire format): `--osc HOST:PORT` takes the address
// space of osc_address_space.hpp through the JSON API's command layer;
// `--osc-out HOST:PORT` sends the AU values that changed, one bundle per tick.
// docs/streams.md.
#pragma once

#include "runtime/plugin.hpp"

namespace facsrig::plugins::osc {
std::unique_ptr<runtime::Plugin> makeOscPlugin();
}
