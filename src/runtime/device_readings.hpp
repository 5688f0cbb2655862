// What the connected devices are doing, for displays (the control panel's
// Devices section): each device, its mapping, bank and mode, and the live
// value of each control the active bank binds, with the AU channels it moves.
// The devices plug-in publishes a snapshot from the simulation thread a few
// times a second while someone watches; readers take a shared copy on any
// thread. Plain data: the runtime knows nothing of mappings or SDL.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace facsrig::runtime {

struct ControlReading {
  std::string control;  // "lefty", "a", a HID field name
  std::string role;     // "binding", "wheel", "intensity", "action"
  double input = 0.0;   // as the device sends it: axes -1..1, triggers 0..1, buttons 0/1
  double drive = 0.0;   // after the binding's shaping (dead zone, curve, invert): 0..1
  bool known = false;   // the device has reported this control since it was attached
  std::string moves;    // "AU12L AU12R", "wheel (6 emotions)", "preset happiness"
};

struct DeviceReading {
  std::string key, name;       // "gamepad:045e:028e:...", "Xbox 360 Controller"
  std::string mapping, file;   // the mapping's name and file
  std::string bank, mode, emotion;
  std::vector<ControlReading> controls;
};

struct DeviceReadings {
  std::uint64_t tick = 0;  // when it was taken
  std::vector<DeviceReading> devices;
};

// Bounds of one snapshot: a hostile or huge mapping cannot make it grow.
inline constexpr std::size_t kMaxDeviceReadings = 16;
inline constexpr std::size_t kMaxControlReadings = 64;

class DeviceReadingsBoard {
 public:
  // A reader says it wants readings (publishers skip the work otherwise).
  void watch() { watched_ = true; }
  bool watched() const { return watched_; }
  void publish(DeviceReadings r) {
    auto next = std::make_shared<const DeviceReadings>(std::move(r));
    std::lock_guard lock(mutex_);
    latest_ = std::move(next);
  }
  // Null until the first publication.
  std::shared_ptr<const DeviceReadings> latest() const {
    std::lock_guard lock(mutex_);
    return latest_;
  }

 private:
  std::atomic<bool> watched_{false};
  mutable std::mutex mutex_;
  std::shared_ptr<const DeviceReadings> latest_;
};

}  // namespace facsrig::runtime
