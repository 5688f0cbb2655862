#include "devices/hid_source.hpp"

#include <cstdio>

#include "core/log.hpp"

namespace facsrig::devices {

bool parseVidPid(const std::string& s, std::uint16_t* vid, std::uint16_t* pid) {
  unsigned v = 0, p = 0;
  char tail = 0;
  if (s.size() < 3 || s.size() > 9 || std::sscanf(s.c_str(), "%4x:%4x%c", &v, &p, &tail) != 2) return false;
  *vid = std::uint16_t(v);
  *pid = std::uint16_t(p);
  return true;
}

HidSource::HidSource(std::shared_ptr<HidBackend> backend, std::unique_ptr<HotplugMonitor> hotplug,
                     std::function<bool(const input::DeviceInfo&)> wanted, double rescanSeconds)
    : backend_(std::move(backend)), hotplug_(std::move(hotplug)), wanted_(std::move(wanted)), rescanSeconds_(rescanSeconds) {}

std::string HidSource::keyOf(const input::DeviceInfo& d) {
  // The serial survives a replug; the path does not, so it is the fallback only.
  return "hid:" + input::vidPidString(d.vendorId, d.productId) + ":" + std::to_string(d.interfaceNumber) + ":" +
         std::to_string(d.usagePage) + ":" + std::to_string(d.usage) + ":" + (d.serial.empty() ? d.path : d.serial);
}

void HidSource::rescan(std::vector<input::DeviceEvent>& out) {
  const std::vector<input::DeviceInfo> present = backend_->enumerate();
  std::set<std::string> seen;
  for (input::DeviceInfo d : present) {
    d.kind = input::DeviceKind::Hid;
    d.key = keyOf(d);
    seen.insert(d.key);
    if (open_.count(d.key) || !wanted_(d)) continue;
    std::string error;
    auto h = backend_->open(d, &error);
    if (!h) {
      if (warned_.insert(d.key).second) core::logWarn("devices: " + input::vidPidString(d.vendorId, d.productId) + ": " + error);
      continue;
    }
    warned_.erase(d.key);
    input::DeviceEvent e;
    e.type = input::DeviceEvent::Type::Added;
    e.device = d.key;
    e.info = d;
    out.push_back(std::move(e));
    const std::string key = d.key;  // d is moved from below
    open_[key] = Open{std::move(d), std::move(h)};
  }
  for (auto it = open_.begin(); it != open_.end();) it = seen.count(it->first) ? std::next(it) : remove(it, out);
}

std::map<std::string, HidSource::Open>::iterator HidSource::remove(std::map<std::string, Open>::iterator it,
                                                                   std::vector<input::DeviceEvent>& out) {
  input::DeviceEvent e;
  e.type = input::DeviceEvent::Type::Removed;
  e.device = it->first;
  out.push_back(std::move(e));
  return open_.erase(it);
}

void HidSource::poll(double time, std::vector<input::DeviceEvent>& out) {
  const bool notice = hotplug_ && hotplug_->changed();
  if (notice || lastScan_ < 0.0 || time - lastScan_ >= rescanSeconds_) {
    lastScan_ = time;
    rescan(out);
  }
  for (auto it = open_.begin(); it != open_.end();) {
    bool gone = false;
    for (int i = 0; i < kMaxReportsPerPoll; ++i) {
      const int n = it->second.handle->read(buf_);
      if (n == 0) break;
      if (n < 0) {
        gone = true;
        break;
      }
      input::DeviceEvent e;
      e.type = input::DeviceEvent::Type::Report;
      e.device = it->first;
      e.report.assign(buf_.begin(), buf_.begin() + n);
      out.push_back(std::move(e));
    }
    it = gone ? remove(it, out) : std::next(it);
  }
}

}  // namespace facsrig::devices
