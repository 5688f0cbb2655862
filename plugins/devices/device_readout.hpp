// The devices' live state as the runtime's plain DeviceReadings (for the
// control panel): each attached device, its mapping, bank and mode, and per
// control of the active bank its input, its shaped drive and what it moves.
#pragma once

#include <cstdint>

#include "input/device_hub.hpp"
#include "runtime/device_readings.hpp"

namespace facsrig::plugins::devices {

// On the simulation thread (the hub's). Bounded by kMaxDeviceReadings and
// kMaxControlReadings.
runtime::DeviceReadings readDevices(const input::DeviceHub& hub, std::uint64_t tick);

}  // namespace facsrig::plugins::devices
