// `facsrig devices`: what is plugged in and which mapping each device gets.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <memory>

#include "app/commands.hpp"
#include "devices/hidapi_backend.hpp"
#include "plugins/devices/mapping_files.hpp"
#include "devices/replay_source.hpp"
#include "devices/sdl_gamepad_source.hpp"

namespace facsrig::app {
namespace {

struct DevicesSettings {
  std::vector<std::string> mappings;
  std::string gcdb, replay;
};

std::string hex4(unsigned v) {
  char b[8];
  std::snprintf(b, sizeof b, "0x%04x", v);
  return b;
}

void print(const input::DeviceInfo& d, const std::vector<input::Mapping>& ms) {
  std::cout << "  " << input::vidPidString(d.vendorId, d.productId) << "  \"" << d.name << "\"";
  if (!d.manufacturer.empty()) std::cout << " by \"" << d.manufacturer << "\"";
  std::cout << "\n";
  if (d.kind == input::DeviceKind::Hid)
    std::cout << "      usage page " << hex4(d.usagePage) << " usage " << hex4(d.usage) << ", interface " << d.interfaceNumber << "\n";
  if (!d.guid.empty()) std::cout << "      SDL GUID " << d.guid << "\n";
  if (!d.serial.empty()) std::cout << "      serial " << d.serial << "\n";
  if (!d.path.empty()) std::cout << "      path " << d.path << "\n";
  const input::Mapping* m = findMapping(ms, d);
  std::cout << "      mapping: " << (m ? "\"" + m->name + "\" (" + m->file + ")" : std::string("none matches")) << "\n";
}

int runDevices(const DevicesSettings& s) {
  std::vector<input::Mapping> ms;
  std::string error;
  if (!plugins::devices::loadMappingSet(s.mappings, true, ms, &error)) {
    std::cerr << "facsrig devices: " << error << "\n";
    return 1;
  }
  // A mappings file the user names must be there, whatever SDL can do.
  if (!s.gcdb.empty() && !devices::SdlGamepadSource::checkDatabase(s.gcdb, &error)) {
    std::cerr << "facsrig devices: " << error << "\n";
    return 1;
  }
  std::cout << "Gamepads (SDL game controllers):\n";
  std::vector<input::DeviceEvent> events;
  auto pads = devices::SdlGamepadSource::open(s.gcdb, &error);
  if (!pads && !s.gcdb.empty()) {
    std::cerr << "facsrig devices: " << error << "\n";
    return 1;
  }
  if (!pads) {
    std::cout << "  unavailable: " << error << "\n";
  } else {
    pads->poll(0.0, events);
    int n = 0;
    for (const input::DeviceEvent& e : events)
      if (e.type == input::DeviceEvent::Type::Added) {
        print(e.info, ms);
        ++n;
      }
    for (const std::string& j : pads->unmappedJoysticks()) {
      std::cout << "  joystick \"" << j << "\": no SDL game controller mapping (add one with --gamecontrollerdb)\n";
      ++n;
    }
    if (!n) std::cout << "  none found\n";
  }
  std::cout << "HID devices (hidapi):\n";
  devices::HidapiBackend hid;
  const auto list = hid.enumerate();
  if (!hid.ok()) std::cout << "  unavailable: hid_init failed\n";
  else if (list.empty()) std::cout << "  none found (no /dev/hidraw* readable by this user?)\n";
  for (const input::DeviceInfo& d : list) print(d, ms);
  if (!s.replay.empty()) {
    auto r = devices::ReplaySource::load(s.replay);
    if (auto* e = std::get_if<std::string>(&r)) {
      std::cerr << "facsrig devices: --device-replay " << *e << "\n";
      return 1;
    }
    std::cout << "Devices in " << s.replay << ":\n";
    events.clear();
    auto& replay = *std::get<std::unique_ptr<devices::ReplaySource>>(r);
    replay.poll(0.0, events);  // the replay's clock starts at its first poll
    replay.poll(1e12, events);
    for (const input::DeviceEvent& e : events)
      if (e.type == input::DeviceEvent::Type::Added) print(e.info, ms);
  }
  std::cout << "Mappings loaded:\n";
  for (const input::Mapping& m : ms) std::cout << "  \"" << m.name << "\" (" << deviceKindName(m.kind) << ") " << m.file << "\n";
  return 0;
}

}  // namespace

CommandEntry addDevicesCommand(CLI::App& app) {
  auto s = std::make_shared<DevicesSettings>();
  CLI::App* sub = app.add_subcommand("devices", "List gamepads and HID devices and the mapping each would get");
  sub->add_option("--mapping", s->mappings, "Also consider this mapping file (repeatable)")->type_name("FILE");
  sub->add_option("--gamecontrollerdb", s->gcdb, "Extra SDL game controller mappings (gamecontrollerdb.txt)")->type_name("FILE");
  sub->add_option("--device-replay", s->replay, "Also list the devices a replay file plugs in")->type_name("FILE");
  return {sub, [s] { return runDevices(*s); }};
}

}  // namespace facsrig::app
