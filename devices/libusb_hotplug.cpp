#include "devices/libusb_hotplug.hpp"

#include <libusb.h>

namespace facsrig::devices {
namespace {
int onHotplug(libusb_context*, libusb_device*, libusb_hotplug_event, void* self) {
  static_cast<LibusbHotplug*>(self)->notice();
  return 0;  // stay registered
}
}  // namespace

std::unique_ptr<LibusbHotplug> LibusbHotplug::open(std::string* error) {
  std::unique_ptr<LibusbHotplug> h(new LibusbHotplug());
  if (const int r = libusb_init(&h->ctx_); r != 0) {
    h->ctx_ = nullptr;
    *error = std::string("libusb_init: ") + libusb_error_name(r);
    return nullptr;
  }
  if (!libusb_has_capability(LIBUSB_CAP_HAS_HOTPLUG)) {
    *error = "libusb has no hotplug support here";
    return nullptr;
  }
  const int r = libusb_hotplug_register_callback(
      h->ctx_, libusb_hotplug_event(LIBUSB_HOTPLUG_EVENT_DEVICE_ARRIVED | LIBUSB_HOTPLUG_EVENT_DEVICE_LEFT),
      libusb_hotplug_flag(0), LIBUSB_HOTPLUG_MATCH_ANY, LIBUSB_HOTPLUG_MATCH_ANY, LIBUSB_HOTPLUG_MATCH_ANY,
      &onHotplug, h.get(), &h->handle_);
  if (r != LIBUSB_SUCCESS) {
    *error = std::string("libusb_hotplug_register_callback: ") + libusb_error_name(r);
    return nullptr;
  }
  h->registered_ = true;
  return h;
}

LibusbHotplug::~LibusbHotplug() {
  if (!ctx_) return;
  if (registered_) libusb_hotplug_deregister_callback(ctx_, handle_);
  libusb_exit(ctx_);
}

bool LibusbHotplug::changed() {
  timeval zero{0, 0};
  libusb_handle_events_timeout_completed(ctx_, &zero, nullptr);  // runs the callbacks, never waits
  const bool c = changed_;
  changed_ = false;
  return c;
}

}  // namespace facsrig::devices
