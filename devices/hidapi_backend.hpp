// HidBackend over hidapi (one backend per binary: this build links hidapi-hidraw).
#pragma once

#include "devices/hid_backend.hpp"

namespace facsrig::devices {

class HidapiBackend : public HidBackend {
 public:
  HidapiBackend();  // hid_init
  ~HidapiBackend() override;  // hid_exit
  bool ok() const { return ok_; }
  std::vector<input::DeviceInfo> enumerate() override;
  std::unique_ptr<HidHandle> open(const input::DeviceInfo& d, std::string* error) override;

 private:
  bool ok_ = false;
};

}  // namespace facsrig::devices
