// A mapping file, parsed and validated: which devices it is for and how
// each of their controls becomes AU targets (docs/mappings.md).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/au_controller.hpp"
#include "input/device_event.hpp"
#include "input/hid_field.hpp"
#include "core/idle_motion.hpp"
#include "input/shaping.hpp"

namespace facsrig::input {

// A control's drive (0..1) moves a channel from `atRest` to `atFull`
// (intensities, -5..5: negative values subtract, as in emotion-modify).
struct AuDrive {
  core::ChannelId channel;
  double atFull = 5.0;
  double atRest = 0.0;
};

struct Binding {
  std::string control;
  Shaping shaping;
  std::vector<AuDrive> drives;
  std::string path;  // JSON path in the file, for messages
};

// Polar use of a stick: the angle picks a point on the wheel (neighbours
// blended linearly), the radius is the intensity.
struct WheelPoint {
  double angle = 0.0;                 // degrees, 0 = right, 90 = up
  std::vector<core::AuValue> levels;  // at full radius
  std::string label;                  // the emotion name or "point N"
};
struct Wheel {
  std::string x, y;
  bool yDown = true;                // SDL sticks: +y is down
  Shaping shaping;                  // applied to the radius
  std::vector<WheelPoint> points;   // sorted by angle
  double intensity = 5.0;           // scale of the levels, 0-5
  std::string path;
};

enum class BankMode : std::uint8_t { Direct, EmotionBlend, EmotionModify };
std::string_view bankModeName(BankMode m);  // "direct", "emotion-blend", "emotion-modify"

struct Action {
  enum class Kind : std::uint8_t { Neutral, Preset, Freeze, Idle, Bank, NextBank, PreviousBank, Emotion };
  Kind kind = Kind::Neutral;
  std::string control;
  std::string preset;       // Preset
  double intensity = 5.0;   // Preset
  std::size_t bank = 0;     // Bank (index)
  std::string emotion;      // Emotion
  std::vector<core::IdleBehaviour> idle;  // Idle
  bool whileHeld = false;   // Freeze: frozen only while the control is held
  std::string path;
};

struct EmotionModify {
  std::string emotion;                 // the initial emotion (a preset name)
  std::optional<Binding> intensity;    // a control scaling the emotion 0..1 (no drives)
  std::vector<std::string> emotions;   // every emotion this bank can select
};

struct Bank {
  std::string name;
  BankMode mode = BankMode::Direct;
  bool releaseOnLeave = false;  // false: its AUs keep their values when another bank is chosen
  std::vector<Binding> bindings;
  std::vector<Wheel> wheels;
  std::optional<EmotionModify> modify;
  std::vector<Action> actions;
  std::string path;
};

struct HidReportLayout {
  int id = 0;
  int size = 0;  // bytes, as hid_read returns them (including the id byte when numbered)
};

struct DeviceMatch {
  bool anyGamepad = false;
  std::optional<std::uint16_t> vendorId, productId, usagePage, usage;
  std::string name;  // glob, case-insensitive: * and ?
  std::string guid, serial;
  bool matches(DeviceKind kind, const DeviceInfo& d) const;
  int specificity() const;  // higher wins when several mappings match
};

struct Mapping {
  std::string file;
  std::string name, description;
  DeviceKind kind = DeviceKind::Gamepad;
  DeviceMatch match;
  double speed = 0.5;         // per 1/60 s (OpenFACS semantics)
  double releaseSpeed = 0.1;  // on unplug and bank release
  std::vector<HidReportLayout> reports;
  std::vector<HidField> fields;
  std::vector<Action> actions;  // global: whatever bank is active
  std::vector<Bank> banks;
  std::size_t initialBank = 0;

  bool matches(const DeviceInfo& d) const { return match.matches(kind, d); }
};

// Parses and validates a mapping; the error names `source`, the JSON path and the reason.
std::variant<Mapping, std::string> parseMapping(std::string_view text, const std::string& source);
std::variant<Mapping, std::string> loadMapping(const std::string& path);

// The most specific mapping that matches, or null.
const Mapping* findMapping(std::span<const Mapping> mappings, const DeviceInfo& d);

bool globMatch(std::string_view pattern, std::string_view text);  // case-insensitive

}  // namespace facsrig::input
