// USB hot-plug notices from libusb's hotplug callbacks, so HID devices are
// reopened as soon as they come back (hidapi itself has no hot-plug).
#pragma once

#include <memory>
#include <string>

#include "devices/hid_backend.hpp"

struct libusb_context;

namespace facsrig::devices {

class LibusbHotplug : public HotplugMonitor {
 public:
  // Null with a message when libusb cannot init or has no hotplug support.
  static std::unique_ptr<LibusbHotplug> open(std::string* error);
  ~LibusbHotplug() override;
  bool changed() override;
  void notice() { changed_ = true; }  // from the libusb callback

 private:
  LibusbHotplug() = default;
  libusb_context* ctx_ = nullptr;
  int handle_ = 0;
  bool registered_ = false;
  bool changed_ = false;
};

}  // namespace facsrig::devices
