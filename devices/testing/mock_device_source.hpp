// A DeviceSource a test or benchmark feeds by hand (a mock gamepad).
#pragma once

#include <memory>
#include <vector>

#include "input/device_event.hpp"

namespace facsrig::devices {

class MockDeviceSource : public input::DeviceSource {
 public:
  // The queue the test pushes into; the source drains it at each poll.
  explicit MockDeviceSource(std::shared_ptr<std::vector<input::DeviceEvent>> queue) : queue_(std::move(queue)) {}
  std::string_view name() const override { return "mock"; }
  void poll(double, std::vector<input::DeviceEvent>& out) override {
    out.insert(out.end(), queue_->begin(), queue_->end());
    queue_->clear();
  }

 private:
  std::shared_ptr<std::vector<input::DeviceEvent>> queue_;
};

}  // namespace facsrig::devices
