// One attached device playing the face through its mapping: control values
// in, TargetRequests out (merge=true, the device's own SourceId).
//
// Combining with other sources (docs/mappings.md, "Device and UDP input"):
// the latest write wins per channel. A device writes a channel only when the
// value its controls give changes; when someone else (the UDP API, a preset,
// a freeze) has moved a channel since, the device "picks it up" again only
// when its controls reach the channel's present target (soft takeover), so
// neither source makes the face jump and neither can leave it stuck: reset
// from either side clears everything, an unplug releases the device's channels.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "core/au_controller.hpp"
#include "input/mapping.hpp"

namespace facsrig::input {

struct EngineStats {
  std::uint64_t events = 0;          // control values and reports taken
  std::uint64_t unknownControls = 0; // control names this mapping does not know
  std::uint64_t reports = 0;         // HID reports decoded
  std::uint64_t shortReports = 0;    // shorter than the mapping's report size: ignored
  std::uint64_t unknownReports = 0;  // report id the mapping does not describe: ignored
  std::uint64_t requests = 0;        // TargetRequests applied
  std::uint64_t actions = 0;
};

class MappingEngine {
 public:
  MappingEngine(const Mapping& mapping, core::SourceId source, int tickHz);

  // A normalised control value (see DeviceEvent). Unknown names are counted.
  void setControl(std::string_view control, double value);
  enum class ReportResult : std::uint8_t { Ok, Short, UnknownId };
  // A raw HID input report: decoded into the mapping's fields, or ignored and counted.
  ReportResult onReport(std::span<const std::uint8_t> report);

  // Once per simulation tick: fires the actions pressed since the last tick,
  // then writes the channels whose values changed.
  void tick(core::AuController& c);
  // The device went away: its channels return to rest at the release speed.
  void release(core::AuController& c);

  // Channels some bank drives that this face cannot show (they are skipped).
  std::vector<core::ChannelId> unsupported(const core::AuController& c) const;

  core::SourceId source() const { return source_; }
  const Mapping& mapping() const { return mapping_; }
  const Bank& bank() const { return mapping_.banks[bank_]; }
  const std::string& emotion() const { return emotion_; }
  const EngineStats& stats() const { return stats_; }

  // For displays (mapping_readout.cpp): a control's last value as the device
  // sent it, or nothing when the name is unknown or not reported yet, and a
  // binding's drive after its shaping (0..1).
  std::optional<double> controlInput(std::string_view control) const;
  double bindingDrive(const Binding& b) const;

 private:
  struct Pending {
    const Action* action;
    bool pressed;
  };
  void setControlIndex(std::size_t i, double value);
  void execute(const Action& a, bool pressed, core::AuController& c);
  void switchBank(std::size_t to, core::AuController& c);
  void forgetWrites();
  double controlValue(const Binding& b, std::size_t control) const;
  void dropUnshownHold(const Binding& x, ShapingState& st, std::size_t control, const core::AuController& c);

  const Mapping& mapping_;
  core::SourceId source_;
  int tickHz_;
  std::size_t bank_;
  std::string emotion_;

  std::unordered_map<std::string, std::size_t> controlIndex_;
  std::vector<double> value_;
  std::vector<bool> bipolar_, pressed_, latched_;
  // A HID field's value is unknown until the device's first report (an
  // inverted fader must not write its full value at plug-in); SDL reports a
  // gamepad's whole state, so its controls start known at rest.
  std::vector<bool> known_;
  std::vector<bool> live_;  // per channel, this tick: some control that drives it is known
  std::vector<std::vector<const Action*>> globalActions_;  // per control

  struct BankState {
    std::vector<std::size_t> bindingControl;
    std::vector<ShapingState> binding;
    std::vector<std::pair<std::size_t, std::size_t>> wheelControls;
    std::vector<ShapingState> wheel;
    std::size_t intensityControl = 0;
    ShapingState intensity;
    std::vector<std::vector<const Action*>> actions;  // per control
    std::vector<core::ChannelId> channels;             // every channel the bank can write
  };
  std::vector<BankState> banks_;
  // One tick's steps: what each kind of control drives, then what is sent.
  void driveBindings(const Bank& b, BankState& s, const core::AuController& c);
  void driveWheels(const Bank& b, BankState& s);
  void driveModify(const Bank& b, BankState& s);
  void sendChanged(const BankState& s, core::AuController& c);
  // Per HID report layout: its fields and their control indices.
  std::vector<std::vector<std::pair<const HidField*, std::size_t>>> reportFields_;

  std::vector<Pending> pending_;
  std::vector<double> out_;       // per channel, this tick
  std::vector<double> lastSent_;  // per channel
  std::vector<bool> engaged_;
  std::vector<double> prevValue_;  // what the controls gave last tick
  std::vector<bool> fresh_;        // no previous value to compare with yet (after a bank switch, freeze, neutral)
  core::TargetRequest request_;
  EngineStats stats_;
};

}  // namespace facsrig::input
