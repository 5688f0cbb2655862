#include "plugins/devices/device_readout.hpp"

#include <cstdio>

namespace facsrig::plugins::devices {
namespace {

std::string drivesText(const input::Binding& b) {
  std::string s;
  for (const input::AuDrive& d : b.drives) {
    char level[24];
    std::snprintf(level, sizeof level, d.atRest == 0.0 ? "%.3g" : "%.3g..%.3g", d.atRest == 0.0 ? d.atFull : d.atRest, d.atFull);
    s += (s.empty() ? "" : " ") + core::channel(d.channel).name + (d.atFull == 5.0 && d.atRest == 0.0 ? "" : std::string("@") + level);
  }
  return s;
}

std::string actionText(const input::Action& a, const input::Mapping& m) {
  using K = input::Action::Kind;
  switch (a.kind) {
    case K::Neutral: return "neutral";
    case K::Preset: return "preset " + a.preset;
    case K::Freeze: return a.whileHeld ? "freeze while held" : "freeze";
    case K::Idle: return "idle toggle";
    case K::Bank: return "bank " + (a.bank < m.banks.size() ? m.banks[a.bank].name : std::to_string(a.bank));
    case K::NextBank: return "next bank";
    case K::PreviousBank: return "previous bank";
    case K::Emotion: return "emotion " + a.emotion;
  }
  return "action";
}

class ControlList {
 public:
  ControlList(const input::MappingEngine& e, std::vector<runtime::ControlReading>& out) : engine_(e), out_(out) {}
  void add(const std::string& control, const char* role, std::string moves, double drive) {
    if (out_.size() >= runtime::kMaxControlReadings) return;
    runtime::ControlReading r;
    r.control = control;
    r.role = role;
    const auto input = engine_.controlInput(control);
    r.known = input.has_value();
    r.input = input.value_or(0.0);
    r.drive = drive;
    r.moves = std::move(moves);
    out_.push_back(std::move(r));
  }

 private:
  const input::MappingEngine& engine_;
  std::vector<runtime::ControlReading>& out_;
};

void readControls(const input::MappingEngine& e, runtime::DeviceReading& d) {
  ControlList list(e, d.controls);
  const input::Bank& bank = e.bank();
  for (const input::Binding& b : bank.bindings) list.add(b.control, "binding", drivesText(b), e.bindingDrive(b));
  for (const input::Wheel& w : bank.wheels) {
    const std::string moves = "wheel of " + std::to_string(w.points.size()) + " points";
    for (const std::string* axis : {&w.x, &w.y}) list.add(*axis, "wheel", moves, 0.0);
  }
  if (bank.modify && bank.modify->intensity)
    list.add(bank.modify->intensity->control, "intensity", "emotion intensity", e.bindingDrive(*bank.modify->intensity));
  for (const input::Action& a : bank.actions) list.add(a.control, "action", actionText(a, e.mapping()), 0.0);
  for (const input::Action& a : e.mapping().actions) list.add(a.control, "action", actionText(a, e.mapping()), 0.0);
}

}  // namespace

runtime::DeviceReadings readDevices(const input::DeviceHub& hub, std::uint64_t tick) {
  runtime::DeviceReadings r;
  r.tick = tick;
  hub.forEachAttached([&](const input::DeviceInfo& info, const input::MappingEngine& e) {
    if (r.devices.size() >= runtime::kMaxDeviceReadings) return;
    runtime::DeviceReading& d = r.devices.emplace_back();
    d.key = info.key;
    d.name = info.name;
    d.mapping = e.mapping().name;
    d.file = e.mapping().file;
    d.bank = e.bank().name;
    d.mode = std::string(bankModeName(e.bank().mode));
    d.emotion = e.emotion();
    readControls(e, d);
  });
  return r;
}

}  // namespace facsrig::plugins::devices
