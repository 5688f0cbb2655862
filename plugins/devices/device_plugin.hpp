// Gamepads and HID devices playing the live rig: --mapping, --device-replay,
// --no-devices, --gamecontrollerdb.
#pragma once

#include "runtime/plugin.hpp"

namespace facsrig::plugins::devices {
std::unique_ptr<runtime::Plugin> makeDevicePlugin();
}
