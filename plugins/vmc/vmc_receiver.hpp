// The VMC receiver's state machine, transport-free: messages from one
// sender in, one TargetRequest per /VMC/Ext/Blend/Apply (and per head bone)
// out. A packet is checked whole before any of it is taken.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "plugins/streams/arkit_input.hpp"
#include "plugins/streams/osc_codec.hpp"

namespace facsrig::plugins::vmc {

class VmcReceiver {
 public:
  static constexpr std::size_t kMaxPendingNames = 256;  // per frame

  explicit VmcReceiver(const streams::ArkitInput& arkit) : arkit_(arkit), weights_(arkit.targetCount(), 0.0) {}

  // Checks a packet's messages; the reason when one is malformed (wrong
  // argument types for a VMC address). Unknown addresses are ignored.
  static std::string check(const std::vector<streams::OscMessage>& messages);

  // Takes checked messages; returns the head requests to apply now. A
  // /VMC/Ext/Blend/Apply completes a frame: only the latest complete frame
  // is solved, once per tick (frame()), so a flood costs one solve a tick.
  std::vector<core::TargetRequest> take(const std::vector<streams::OscMessage>& messages, core::SourceId source, const core::AuController& c);
  // The latest completed frame as AUs, once; nothing if none completed since.
  std::optional<core::TargetRequest> frame(const core::AuController& c);

  std::uint64_t unknownNames() const { return unknownNames_; }
  std::uint64_t frames() const { return frames_; }

 private:
  const streams::ArkitInput& arkit_;
  std::vector<double> weights_;         // this frame's ARKit weights, per profile target
  std::vector<core::AuValue> presets_;  // this frame's VRM preset AUs
  std::size_t pending_ = 0;
  std::vector<double> readyWeights_;  // the latest completed frame
  std::vector<core::AuValue> readyPresets_;
  std::optional<core::SourceId> readySource_;
  std::uint64_t unknownNames_ = 0, frames_ = 0;
};

}  // namespace facsrig::plugins::vmc
