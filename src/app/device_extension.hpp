// Gamepads and HID devices playing the live rig (issue 4): --mapping,
// --device-replay, --no-devices, --gamecontrollerdb.
#pragma once

#include <memory>

#include "run_extension.hpp"

namespace facsrig {
std::unique_ptr<RunExtension> makeDeviceExtension();
}
