// What the device layer reports to the mapping engine: devices that come and
// go, control values (gamepads, already normalised) and raw input reports
// (HID devices, decoded by the mapping). The input layer defines these so it
// never depends on SDL, hidapi or libusb; the device layer implements them.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace facsrig::input {

enum class DeviceKind : std::uint8_t { Gamepad, Hid };
std::string_view deviceKindName(DeviceKind k);  // "gamepad", "hid"

struct DeviceInfo {
  std::string key;  // stable for one physical device across unplug/replug
  DeviceKind kind = DeviceKind::Gamepad;
  std::uint16_t vendorId = 0, productId = 0;
  std::string name, manufacturer, serial, path;
  std::string guid;  // SDL joystick GUID (gamepads)
  std::uint16_t usagePage = 0, usage = 0;
  int interfaceNumber = -1;
};

// "045e:028e"
std::string vidPidString(std::uint16_t vid, std::uint16_t pid);

struct DeviceEvent {
  enum class Type : std::uint8_t { Added, Removed, Control, Report };
  Type type = Type::Control;
  std::string device;  // DeviceInfo::key
  DeviceInfo info;     // Added
  std::string control; // Control: an SDL standard name ("leftx", "a")
  double value = 0.0;  // Control: axes -1..1, triggers 0..1, buttons 0/1
  std::vector<std::uint8_t> report;  // Report: bytes as hid_read returns them
};

// A source of device events, polled once per simulation tick on the
// simulation thread. Implementations never block.
class DeviceSource {
 public:
  virtual ~DeviceSource() = default;
  virtual std::string_view name() const = 0;
  // Appends what happened since the last poll; `time` is simulation seconds.
  virtual void poll(double time, std::vector<DeviceEvent>& out) = 0;
};

}  // namespace facsrig::input
