// The AU controller: per channel a target and a current intensity; each fixed
// tick the current approaches the target (OpenFACS speed semantics) or
// follows an envelope, and idle motion is layered on top.
//
// Several sources (UDP API, devices, timelines) write targets. They combine
// per channel: the latest write wins, and every channel remembers which
// source wrote it last, so a source that goes away (an unplugged pad) can
// release exactly its own channels.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/au_catalog.hpp"
#include "core/envelope.hpp"
#include "core/idle_motion.hpp"

namespace facsrig::core {

using SourceId = std::uint32_t;
inline constexpr SourceId kApiSource = 0;

struct ControllerConfig {
  int tickHz = 60;
  std::uint64_t seed = 0;
  double defaultSpeed = 0.1;  // per 1/60 s, used when a request gives none
};

struct AuValue {
  ChannelId channel;
  double value;
};

// One request to change targets, already validated for syntax and range.
struct TargetRequest {
  std::vector<AuValue> values;
  std::optional<double> speed;  // per 1/60 s; default: config.defaultSpeed
  bool merge = false;           // false: channels not named go to 0
  SourceId source = kApiSource;
  // A timed envelope instead of the speed approach: onset/apex/offset seconds.
  struct Timing {
    double onset = 0.0, apex = -1.0, offset = 0.0;
    Easing easing = Easing::Linear;
  };
  std::optional<Timing> envelope;
};

// A change of one channel's target, as seen by observers such as the recorder.
struct TargetChange {
  std::uint64_t tick;
  ChannelId channel;
  double target;  // the envelope's peak when `envelope` is set
  double speed;
  SourceId source;
  // Set when the change started a timed envelope, so a recording can replay it.
  std::optional<TargetRequest::Timing> envelope = std::nullopt;
};

// Everything a renderer or client needs, copied out once per tick.
struct FaceState {
  std::uint64_t tick = 0;
  std::vector<double> target;   // per channel
  std::vector<double> current;  // per channel, after dynamics
  std::vector<double> output;   // per channel, with the blink added to AU45
  std::array<double, kIdleChannelCount> idleValue{};
  std::array<double, kIdleBehaviourCount> idleGain{};
  std::array<bool, kIdleBehaviourCount> idleEnabled{};
};

class AuController {
 public:
  explicit AuController(ControllerConfig config = {});

  const ControllerConfig& config() const { return config_; }

  // Which channels this face can show (from the rig profile); all by default.
  void setSupported(std::vector<bool> supported);
  bool supported(ChannelId c) const { return supported_[c]; }

  // Reasons the request cannot be applied (unsupported non-zero channels, bad
  // speed); empty when it can. apply() applies only valid requests.
  std::string check(const TargetRequest& r) const;
  bool apply(const TargetRequest& r);

  // All targets to 0 (speed per 1/60 s, default: config).
  void reset(std::optional<double> speed = std::nullopt, SourceId source = kApiSource);
  // Targets of channels last written by `source` go to 0: used when a device
  // disappears so its AUs are released smoothly, never left stuck.
  void release(SourceId source, std::optional<double> speed = std::nullopt);

  // Borrowing: a source that computes its own curve (speech) shows `value`
  // on channel `c` from the next tick on, exactly, above the target other
  // sources keep writing underneath; giveBack() returns the channel, whose
  // value then approaches that target at its own speed. Ignored while frozen.
  void borrow(ChannelId c, double value);
  void giveBack(ChannelId c);
  bool borrowed(ChannelId c) const { return state_[c].lent.has_value(); }

  // Holds every channel at its present value, ignoring new targets, until unfrozen.
  void setFrozen(bool frozen);
  bool frozen() const { return frozen_; }

  void tick();
  std::uint64_t tickCount() const { return tick_; }

  double target(ChannelId c) const { return state_[c].target; }
  double current(ChannelId c) const { return state_[c].current; }
  double output(ChannelId c) const;
  SourceId owner(ChannelId c) const { return state_[c].owner; }

  IdleMotion& idle() { return idle_; }
  const IdleMotion& idle() const { return idle_; }

  FaceState snapshot() const;
  void snapshot(FaceState& out) const;

  // Called for every target change, whatever its source (the recorder uses it).
  void addObserver(std::function<void(const TargetChange&)> observer) {
    observers_.push_back(std::move(observer));
  }

 private:
  struct ChannelState {
    double target = 0.0;
    double current = 0.0;
    double fraction = 1.0;  // per tick
    double speed = 1.0;     // per 1/60 s, as requested
    SourceId owner = kApiSource;
    std::optional<Envelope> envelope;
    std::optional<double> lent;  // the borrower's value, while borrowed
  };
  void setTarget(ChannelId c, double value, double speed, SourceId source,
                 const std::optional<TargetRequest::Timing>& timing);

  ControllerConfig config_;
  std::vector<ChannelState> state_;
  std::vector<bool> supported_;
  std::vector<bool> namedScratch_;  // reused by apply() to avoid an allocation per request
  IdleMotion idle_;
  std::uint64_t tick_ = 0;
  bool frozen_ = false;
  std::vector<std::function<void(const TargetChange&)>> observers_;
  void notify(const TargetChange& change) const {
    for (const auto& o : observers_) o(change);
  }
  ChannelId au45_;
};

}  // namespace facsrig::core
