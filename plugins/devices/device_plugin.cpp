#include "plugins/devices/device_plugin.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>

#include "input/device_hub.hpp"
#include "plugins/devices/device_readout.hpp"
#include "devices/device_recorder.hpp"
#include "devices/hid_source.hpp"
#include "devices/hidapi_backend.hpp"
#include "devices/libusb_hotplug.hpp"
#include "core/log.hpp"
#include "plugins/devices/mapping_files.hpp"
#include "devices/replay_source.hpp"
#include "runtime/rig_runtime.hpp"
#include "devices/sdl_gamepad_source.hpp"

namespace facsrig::plugins::devices {
namespace {

class DevicePlugin : public runtime::Plugin {
 public:
  void addOptions(CLI::App& app) override {
    app.add_option("--mapping", files_, "Device mapping file (JSON; repeatable). The shipped Alfred gamepad map is always last")
        ->type_name("FILE");
    app.add_option("--device-replay", replay_, "Play a recorded device stream (JSON lines) into the rig")->type_name("FILE");
    app.add_flag("--no-devices", noDevices_, "Do not open gamepads or HID devices (a --device-replay still plays)");
    app.add_option("--record-devices", record_, "Record what the devices send as a --device-replay file (never overwritten)")
        ->type_name("FILE");
    app.add_option("--gamecontrollerdb", gcdb_, "Extra SDL game controller mappings (gamecontrollerdb.txt)")->type_name("FILE");
  }

  bool attach(runtime::RigRuntime& rig, std::string* error) override {
    if (!gcdb_.empty() && !facsrig::devices::SdlGamepadSource::checkDatabase(gcdb_, error)) return false;  // even with --no-devices
    std::vector<input::Mapping> mappings;
    if (!loadMappingSet(files_, true, mappings, error)) return false;
    const bool anyHid = std::any_of(mappings.begin(), mappings.end(), [](const input::Mapping& m) { return m.kind == input::DeviceKind::Hid; });
    hub_ = std::make_unique<input::DeviceHub>(std::move(mappings), rig.controllerForSetup().config().tickHz);
    std::shared_ptr<facsrig::devices::DeviceRecorder> rec;
    if (!record_.empty() && !(rec = facsrig::devices::DeviceRecorder::create(record_, error))) return false;
    auto add = [&](std::unique_ptr<input::DeviceSource> src) { hub_->addSource(rec ? recordingSource(std::move(src), rec) : std::move(src)); };
    if (!replay_.empty()) {
      auto r = facsrig::devices::ReplaySource::load(replay_);
      if (auto* e = std::get_if<std::string>(&r)) {
        *error = "--device-replay " + *e;
        return false;
      }
      add(std::move(std::get<std::unique_ptr<facsrig::devices::ReplaySource>>(r)));
    }
    if (!noDevices_) {
      std::string why;
      if (auto pads = facsrig::devices::SdlGamepadSource::open(gcdb_, &why)) {
        add(std::move(pads));
      } else if (!gcdb_.empty()) {
        *error = why;  // the user asked for these mappings: refuse rather than ignore them
        return false;
      } else {
        core::logWarn("devices: gamepads unavailable: " + why);
      }
      if (anyHid) {
        auto hotplug = facsrig::devices::LibusbHotplug::open(&why);
        if (!hotplug) core::logInfo("devices: no USB hot-plug notices (" + why + "); HID devices are rescanned every 2 s");
        const std::vector<input::Mapping>* ms = &hub_->mappings();
        add(std::make_unique<facsrig::devices::HidSource>(
            std::make_shared<facsrig::devices::HidapiBackend>(), std::move(hotplug), [ms](const input::DeviceInfo& d) {
              return std::any_of(ms->begin(), ms->end(), [&](const input::Mapping& m) { return m.kind == input::DeviceKind::Hid && m.matches(d); });
            }));
      }
    }
    rig.setStatus("bank", "-");
    rig.setStatus("mode", "-");
    hub_->setSourceNamer([&rig](const std::string& key) { return rig.registerSource(key); });
    hub_->setStatusSink([&rig](const std::string& k, const std::string& v) { rig.setStatus(k, v); });
    input::DeviceHub* hub = hub_.get();
    rig.addTickHook([hub](core::AuController& c) { hub->tick(c); });
    // A display (the panel) sees each control's live value: a snapshot every
    // 4th tick (15 per second at 60 Hz), only while one watches.
    runtime::DeviceReadingsBoard* board = &rig.deviceReadings();
    rig.addFrameObserver([hub, board](const core::FaceState& f) {
      if (board->watched() && f.tick % 4 == 0) board->publish(readDevices(*hub, f.tick));
    });
    core::logInfo("devices: " + std::to_string(hub_->mappings().size()) + " mapping(s) loaded" +
            (noDevices_ ? "; device hardware off (--no-devices)" : "") + (replay_.empty() ? "" : "; replaying " + replay_));
    return true;
  }

  void detach() override {
    if (!hub_) return;
    const input::HubStats& s = hub_->stats();
    core::logInfo("devices: " + std::to_string(s.plugged) + " plugged, " + std::to_string(s.unplugged) + " unplugged, " +
            std::to_string(s.unmatched) + " without a mapping");
    hub_.reset();  // closes devices and SDL on the thread that opened them
  }

 private:
  std::vector<std::string> files_;
  std::string replay_, gcdb_, record_;
  bool noDevices_ = false;
  std::unique_ptr<input::DeviceHub> hub_;
};

}  // namespace

std::unique_ptr<runtime::Plugin> makeDevicePlugin() { return std::make_unique<DevicePlugin>(); }

}  // namespace facsrig::plugins::devices
