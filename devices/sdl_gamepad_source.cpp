#include "devices/sdl_gamepad_source.hpp"

#include <SDL.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <set>

#include "core/log.hpp"

namespace facsrig::devices {

bool SdlGamepadSource::checkDatabase(const std::string& db, std::string* error) {
  // SDL's own message for a missing file is "Invalid RWops"; say what is wrong.
  std::FILE* f = std::fopen(db.c_str(), "rb");
  if (!f) {
    *error = "--gamecontrollerdb " + db + ": cannot open file: " + std::strerror(errno);
    return false;
  }
  std::fclose(f);
  return true;
}

std::unique_ptr<SdlGamepadSource> SdlGamepadSource::open(const std::string& db, std::string* error) {
  if (!db.empty() && !checkDatabase(db, error)) return nullptr;
  // A rig is played while another window (the face) has focus.
  SDL_SetHint(SDL_HINT_JOYSTICK_ALLOW_BACKGROUND_EVENTS, "1");
  if (SDL_InitSubSystem(SDL_INIT_GAMECONTROLLER) != 0) {
    *error = std::string("SDL game controller init failed: ") + SDL_GetError();
    return nullptr;
  }
  std::unique_ptr<SdlGamepadSource> s(new SdlGamepadSource());
  if (!db.empty()) {
    const int n = SDL_GameControllerAddMappingsFromFile(db.c_str());
    if (n < 0) {
      *error = "--gamecontrollerdb " + db + ": " + SDL_GetError();
      return nullptr;  // the destructor quits the subsystem
    }
    core::logInfo("devices: " + std::to_string(n) + " SDL controller mappings added from " + db);
  }
  return s;
}

SdlGamepadSource::~SdlGamepadSource() {
  for (auto& [_, o] : open_) SDL_GameControllerClose(o.pad);
  SDL_QuitSubSystem(SDL_INIT_GAMECONTROLLER);
}

static double axisValue(SDL_GameController* pad, int axis) {
  const double v = SDL_GameControllerGetAxis(pad, SDL_GameControllerAxis(axis));
  return std::clamp(v / 32767.0, -1.0, 1.0);  // triggers are 0..32767, so 0..1
}

void SdlGamepadSource::poll(double, std::vector<input::DeviceEvent>& out) {
  SDL_GameControllerUpdate();
  // Headless nobody drains SDL's queue; drop joystick events so it cannot fill up.
  if (!SDL_WasInit(SDL_INIT_VIDEO)) SDL_FlushEvents(SDL_JOYAXISMOTION, SDL_CONTROLLERSENSORUPDATE);
  closeDetached(out);
  openAttached(out);
  reportChanges(out);
}

// Gone: closed handles report detached.
void SdlGamepadSource::closeDetached(std::vector<input::DeviceEvent>& out) {
  for (auto it = open_.begin(); it != open_.end();) {
    if (SDL_GameControllerGetAttached(it->second.pad)) {
      ++it;
      continue;
    }
    input::DeviceEvent e;
    e.type = input::DeviceEvent::Type::Removed;
    e.device = it->second.key;
    out.push_back(std::move(e));
    SDL_GameControllerClose(it->second.pad);
    it = open_.erase(it);
  }
}

// New: any joystick index whose instance we have not opened.
void SdlGamepadSource::openAttached(std::vector<input::DeviceEvent>& out) {
  const int n = SDL_NumJoysticks();
  for (int i = 0; i < n; ++i) {
    const SDL_JoystickID id = SDL_JoystickGetDeviceInstanceID(i);
    if (id < 0 || open_.count(id)) continue;
    if (!SDL_IsGameController(i)) {
      if (!warnedUnmapped_[id]) {
        warnedUnmapped_[id] = true;
        const char* nm = SDL_JoystickNameForIndex(i);
        core::logWarn(std::string("devices: joystick \"") + (nm ? nm : "?") +
                "\" has no SDL game controller mapping; add one with --gamecontrollerdb FILE");
      }
      continue;
    }
    SDL_GameController* pad = SDL_GameControllerOpen(i);
    if (!pad) {
      core::logWarn(std::string("devices: cannot open game controller ") + std::to_string(i) + ": " + SDL_GetError());
      continue;
    }
    input::DeviceEvent e;
    e.type = input::DeviceEvent::Type::Added;
    e.info = describe(pad);
    e.device = e.info.key;
    Open o{pad, e.info.key,
           std::vector<double>(std::size_t(SDL_CONTROLLER_AXIS_MAX) + std::size_t(SDL_CONTROLLER_BUTTON_MAX), 0.0)};
    out.push_back(std::move(e));
    open_.emplace(id, std::move(o));
  }
}

// What a pad says of itself, and its key: stable across replug (the GUID and
// serial), plus which of identical pads this is.
input::DeviceInfo SdlGamepadSource::describe(_SDL_GameController* pad) const {
  input::DeviceInfo info;
  info.kind = input::DeviceKind::Gamepad;
  const char* nm = SDL_GameControllerName(pad);
  info.name = nm ? nm : "";
  info.vendorId = SDL_GameControllerGetVendor(pad);
  info.productId = SDL_GameControllerGetProduct(pad);
  if (const char* s = SDL_GameControllerGetSerial(pad)) info.serial = s;
  if (const char* p = SDL_GameControllerPath(pad)) info.path = p;
  char guid[33];
  SDL_JoystickGetGUIDString(SDL_JoystickGetGUID(SDL_GameControllerGetJoystick(pad)), guid, sizeof guid);
  info.guid = guid;
  const std::string base = "sdl:" + info.guid + (info.serial.empty() ? "" : ":" + info.serial);
  std::set<std::string> taken;
  for (auto& [_, o] : open_) taken.insert(o.key);
  info.key = base;
  for (int k = 2; taken.count(info.key); ++k) info.key = base + "#" + std::to_string(k);
  return info;
}

// Changed controls, axes then buttons.
void SdlGamepadSource::reportChanges(std::vector<input::DeviceEvent>& out) {
  auto report = [&](Open& o, std::size_t slot, double v, const char* control) {
    if (v == o.values[slot]) return;
    o.values[slot] = v;
    input::DeviceEvent e;
    e.device = o.key;
    e.control = control;
    e.value = v;
    out.push_back(std::move(e));
  };
  for (auto& [_, o] : open_) {
    for (int a = 0; a < SDL_CONTROLLER_AXIS_MAX; ++a)
      report(o, std::size_t(a), axisValue(o.pad, a), SDL_GameControllerGetStringForAxis(SDL_GameControllerAxis(a)));
    for (int b = 0; b < SDL_CONTROLLER_BUTTON_MAX; ++b)
      report(o, std::size_t(SDL_CONTROLLER_AXIS_MAX + b),
             SDL_GameControllerGetButton(o.pad, SDL_GameControllerButton(b)) ? 1.0 : 0.0,
             SDL_GameControllerGetStringForButton(SDL_GameControllerButton(b)));
  }
}

std::vector<std::string> SdlGamepadSource::unmappedJoysticks() const {
  std::vector<std::string> out;
  for (int i = 0; i < SDL_NumJoysticks(); ++i)
    if (!SDL_IsGameController(i)) {
      const char* nm = SDL_JoystickNameForIndex(i);
      out.push_back(nm ? nm : "?");
    }
  return out;
}

}  // namespace facsrig::devices
