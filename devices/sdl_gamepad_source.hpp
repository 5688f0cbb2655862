// Gamepads through SDL2's GameController API: every pad SDL has a mapping
// for, under SDL's standard control names.
//
// Threading: SDL is initialised (SDL_INIT_GAMECONTROLLER) by open() on the
// thread that sets the rig up; poll() runs on the simulation thread and
// never pumps the event queue. It calls SDL_GameControllerUpdate() (which
// takes SDL's joystick lock and runs hot-plug detection) and compares the
// device list and control states with the previous tick. So it works
// headless, and beside a window whose main thread pumps SDL events, without
// either thread stealing the other's events: SDL_CONTROLLERDEVICEADDED/
// REMOVED events would be consumed by whichever thread polls the queue first.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "input/device_event.hpp"

struct _SDL_GameController;

namespace facsrig::devices {

class SdlGamepadSource : public input::DeviceSource {
 public:
  // Initialises SDL's game controller subsystem and loads extra mappings
  // from a gamecontrollerdb.txt (empty: none). Null with a message on failure.
  static std::unique_ptr<SdlGamepadSource> open(const std::string& gamecontrollerdb, std::string* error);
  // Whether a --gamecontrollerdb file can be read; false with "--gamecontrollerdb F: cannot open file: reason".
  static bool checkDatabase(const std::string& gamecontrollerdb, std::string* error);
  ~SdlGamepadSource() override;

  std::string_view name() const override { return "sdl-gamepad"; }
  void poll(double time, std::vector<input::DeviceEvent>& out) override;

  // Joysticks SDL sees that have no game controller mapping (names), for `facsrig devices`.
  std::vector<std::string> unmappedJoysticks() const;

 private:
  SdlGamepadSource() = default;
  void closeDetached(std::vector<input::DeviceEvent>& out);
  void openAttached(std::vector<input::DeviceEvent>& out);
  input::DeviceInfo describe(_SDL_GameController* pad) const;
  void reportChanges(std::vector<input::DeviceEvent>& out);
  struct Open {
    _SDL_GameController* pad;
    std::string key;
    std::vector<double> values;  // axes then buttons, last reported
  };
  std::map<int, Open> open_;  // by SDL instance id
  std::map<int, bool> warnedUnmapped_;
};

}  // namespace facsrig::devices
