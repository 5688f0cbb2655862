// The HID boundary: enumerate devices, open one, read its input reports
// without blocking; and a hot-plug monitor saying when to look again.
// hidapi and libusb implement it for real devices, the mocks for tests.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "input/device_event.hpp"

namespace facsrig::devices {

class HidHandle {
 public:
  virtual ~HidHandle() = default;
  // One input report into `buf`: its length, 0 when none is waiting, -1 when
  // the device has gone. Never blocks.
  virtual int read(std::span<std::uint8_t> buf) = 0;
};

class HidBackend {
 public:
  virtual ~HidBackend() = default;
  // Every HID interface present (kind Hid; key left empty).
  virtual std::vector<input::DeviceInfo> enumerate() = 0;
  virtual std::unique_ptr<HidHandle> open(const input::DeviceInfo& d, std::string* error) = 0;
};

class HotplugMonitor {
 public:
  virtual ~HotplugMonitor() = default;
  // True when devices arrived or left since the last call. Never blocks.
  virtual bool changed() = 0;
};

// "vvvv:pppp" (hex) to ids; false when malformed.
bool parseVidPid(const std::string& s, std::uint16_t* vid, std::uint16_t* pid);

}  // namespace facsrig::devices
