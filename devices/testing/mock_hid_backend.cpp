#include "devices/testing/mock_hid_backend.hpp"

#include <algorithm>

namespace facsrig::devices {
namespace {
class MockHandle : public HidHandle {
 public:
  explicit MockHandle(std::shared_ptr<void> dev, std::deque<std::vector<std::uint8_t>>* q, const bool* present)
      : dev_(std::move(dev)), q_(q), present_(present) {}
  int read(std::span<std::uint8_t> buf) override {
    if (!*present_) return -1;
    if (q_->empty()) return 0;
    const auto& r = q_->front();
    const std::size_t n = std::min(r.size(), buf.size());
    std::copy_n(r.begin(), n, buf.begin());
    q_->pop_front();
    return int(n);
  }

 private:
  std::shared_ptr<void> dev_;  // keeps the device state alive
  std::deque<std::vector<std::uint8_t>>* q_;
  const bool* present_;
};
}  // namespace

void MockHidBackend::plug(input::DeviceInfo d) {
  d.kind = input::DeviceKind::Hid;
  auto dev = std::make_shared<Dev>();
  dev->info = d;
  devices_[d.path] = dev;  // the old state (if any) lives on in its stale handle
}

void MockHidBackend::unplug(const std::string& path) {
  auto it = devices_.find(path);
  if (it == devices_.end()) return;
  it->second->present = false;
  devices_.erase(it);
}

void MockHidBackend::push(const std::string& path, std::vector<std::uint8_t> report) {
  auto it = devices_.find(path);
  if (it != devices_.end()) it->second->reports.push_back(std::move(report));
}

std::vector<input::DeviceInfo> MockHidBackend::enumerate() {
  std::vector<input::DeviceInfo> out;
  for (auto& [_, d] : devices_) out.push_back(d->info);
  return out;
}

std::unique_ptr<HidHandle> MockHidBackend::open(const input::DeviceInfo& d, std::string* error) {
  auto it = devices_.find(d.path);
  if (openFails_ || it == devices_.end()) {
    *error = "cannot open " + d.path + " (mock)";
    return nullptr;
  }
  ++opens_;
  auto dev = it->second;
  return std::make_unique<MockHandle>(dev, &dev->reports, &dev->present);
}

}  // namespace facsrig::devices
