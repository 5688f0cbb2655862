#include "devices/hidapi_backend.hpp"

#include <hidapi.h>


namespace facsrig::devices {
namespace {

std::string utf8(const wchar_t* w) {
  std::string s;
  if (!w) return s;
  for (; *w; ++w) {
    const auto c = static_cast<std::uint32_t>(*w);
    if (c < 0x80) {
      s += char(c);
    } else if (c < 0x800) {
      s += char(0xc0 | (c >> 6));
      s += char(0x80 | (c & 0x3f));
    } else if (c < 0x10000) {
      s += char(0xe0 | (c >> 12));
      s += char(0x80 | ((c >> 6) & 0x3f));
      s += char(0x80 | (c & 0x3f));
    } else if (c < 0x110000) {
      s += char(0xf0 | (c >> 18));
      s += char(0x80 | ((c >> 12) & 0x3f));
      s += char(0x80 | ((c >> 6) & 0x3f));
      s += char(0x80 | (c & 0x3f));
    }
  }
  return s;
}

class HidapiHandle : public HidHandle {
 public:
  explicit HidapiHandle(hid_device* d) : d_(d) {}
  ~HidapiHandle() override { hid_close(d_); }
  int read(std::span<std::uint8_t> buf) override { return hid_read(d_, buf.data(), buf.size()); }

 private:
  hid_device* d_;
};

}  // namespace

HidapiBackend::HidapiBackend() : ok_(hid_init() == 0) {}
HidapiBackend::~HidapiBackend() { hid_exit(); }

std::vector<input::DeviceInfo> HidapiBackend::enumerate() {
  std::vector<input::DeviceInfo> out;
  if (!ok_) return out;
  hid_device_info* list = hid_enumerate(0, 0);
  for (hid_device_info* i = list; i; i = i->next) {
    input::DeviceInfo d;
    d.kind = input::DeviceKind::Hid;
    d.vendorId = i->vendor_id;
    d.productId = i->product_id;
    d.path = i->path ? i->path : "";
    d.serial = utf8(i->serial_number);
    d.manufacturer = utf8(i->manufacturer_string);
    d.name = utf8(i->product_string);
    d.usagePage = i->usage_page;
    d.usage = i->usage;
    d.interfaceNumber = i->interface_number;
    out.push_back(std::move(d));
  }
  hid_free_enumeration(list);
  return out;
}

std::unique_ptr<HidHandle> HidapiBackend::open(const input::DeviceInfo& d, std::string* error) {
  hid_device* h = hid_open_path(d.path.c_str());
  if (!h) {
    *error = "cannot open " + d.path + " (permissions? a udev rule giving your user access to hidraw usually fixes it)";
    return nullptr;
  }
  hid_set_nonblocking(h, 1);
  return std::make_unique<HidapiHandle>(h);
}

}  // namespace facsrig::devices
