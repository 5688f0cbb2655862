// Mock HID hardware for tests and benchmarks (this machine has no hidraw):
// devices plugged and unplugged at will, input reports queued by hand.
#pragma once

#include <deque>
#include <map>
#include <memory>

#include "devices/hid_backend.hpp"

namespace facsrig::devices {

class MockHidBackend : public HidBackend {
 public:
  // Adds a device (its path identifies it here); a replug of the same path is a new plug.
  void plug(input::DeviceInfo d);
  // The device disappears: open handles read -1, enumeration no longer lists it.
  void unplug(const std::string& path);
  // Queues one input report for the device's open handle.
  void push(const std::string& path, std::vector<std::uint8_t> report);
  void setOpenFails(bool fails) { openFails_ = fails; }
  int opens() const { return opens_; }

  std::vector<input::DeviceInfo> enumerate() override;
  std::unique_ptr<HidHandle> open(const input::DeviceInfo& d, std::string* error) override;

 private:
  struct Dev {
    input::DeviceInfo info;
    bool present = true;
    std::deque<std::vector<std::uint8_t>> reports;
  };
  std::map<std::string, std::shared_ptr<Dev>> devices_;
  bool openFails_ = false;
  int opens_ = 0;
};

// A hot-plug monitor the test pokes.
class MockHotplug : public HotplugMonitor {
 public:
  explicit MockHotplug(std::shared_ptr<bool> flag) : flag_(std::move(flag)) {}
  bool changed() override {
    const bool c = *flag_;
    *flag_ = false;
    return c;
  }

 private:
  std::shared_ptr<bool> flag_;
};

}  // namespace facsrig::devices
