// HID devices as a DeviceSource: opens the devices a mapping wants, reads
// their input reports without blocking, notices them leaving (a failed read
// or their absence from the enumeration) and reopens them when they return
// (on a hot-plug notice, and by a slow periodic rescan for devices such as
// Bluetooth ones that libusb does not see).
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>

#include "devices/hid_backend.hpp"

namespace facsrig::devices {

class HidSource : public input::DeviceSource {
 public:
  HidSource(std::shared_ptr<HidBackend> backend, std::unique_ptr<HotplugMonitor> hotplug,
            std::function<bool(const input::DeviceInfo&)> wanted, double rescanSeconds = 2.0);
  std::string_view name() const override { return "hid"; }
  void poll(double time, std::vector<input::DeviceEvent>& out) override;
  std::size_t openCount() const { return open_.size(); }

  static std::string keyOf(const input::DeviceInfo& d);
  static constexpr int kMaxReportsPerPoll = 256;  // bounds the work of one tick

 private:
  void rescan(std::vector<input::DeviceEvent>& out);
  struct Open {
    input::DeviceInfo info;
    std::unique_ptr<HidHandle> handle;
  };
  // Closes a device (unplugged or failing) and reports it removed.
  std::map<std::string, Open>::iterator remove(std::map<std::string, Open>::iterator it, std::vector<input::DeviceEvent>& out);
  std::shared_ptr<HidBackend> backend_;
  std::unique_ptr<HotplugMonitor> hotplug_;
  std::function<bool(const input::DeviceInfo&)> wanted_;
  double rescanSeconds_;
  double lastScan_ = -1.0;
  std::map<std::string, Open> open_;
  std::set<std::string> warned_;
  std::vector<std::uint8_t> buf_ = std::vector<std::uint8_t>(4096);
};

}  // namespace facsrig::devices
