// Idle "livingness" motion, as published by OpenFACS (Cuculo & D'Amelio 2019):
// blinks at Normal(6 s, 2 s) intervals and bounded random walks of the mouth
// corners, eyelids and neck. Plain state over a seeded Random: the same seed
// and tick rate give the same motion.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include "core/random.hpp"

namespace facsrig::core {

enum class IdleBehaviour : std::uint8_t { Blink, Mouth, Eyelids, Neck };
inline constexpr std::size_t kIdleBehaviourCount = 4;
std::string_view idleBehaviourName(IdleBehaviour b);  // "blink", "mouth", ...

enum class IdleChannel : std::uint8_t { MouthL, MouthR, EyelidL, EyelidR, NeckTwist, NeckTilt };
inline constexpr std::size_t kIdleChannelCount = 6;
std::string_view idleChannelName(IdleChannel c);  // "mouth_L", ..., "neck_tilt"
IdleBehaviour behaviourOf(IdleChannel c);

// One bounded walk: each step, with probability 0.8 it moves; up by `step`
// with probability p = 1 - (a + b m), else down; m stays in [-1, 1].
struct IdleWalk {
  double a, b, step;
  double m = 0.0;
  void advance(Random& rng);
};

struct BlinkParams {
  double meanInterval = 6.0;   // s
  double sdInterval = 2.0;     // s
  double minInterval = 0.1;    // draws below this are redrawn
  double duration = 0.36;      // s: closes linearly then opens linearly
};

class IdleMotion {
 public:
  IdleMotion(std::uint64_t seed, int tickHz);

  // Advances to the state after tick number `tick` (called once per tick, in order).
  void tick(std::uint64_t tick);

  void setEnabled(IdleBehaviour b, bool on) { enabled_[std::size_t(b)] = on; }
  void setAllEnabled(bool on) { enabled_.fill(on); }
  // Ends every fade at once, so a run that starts with idle off starts still
  // (offline rendering) instead of fading the idle motion out over 0.5 s.
  void settle() {
    for (std::size_t i = 0; i < kIdleBehaviourCount; ++i) gain_[i] = enabled_[i] ? 1.0 : 0.0;
  }
  bool enabled(IdleBehaviour b) const { return enabled_[std::size_t(b)]; }

  // Eyelid closure added by the blink, 0 (open) to 1 (closed).
  double blinkClosure() const { return blinkClosure_; }
  // Walk value m in [-1, 1] of an idle channel.
  double walkValue(IdleChannel c) const { return walks_[std::size_t(c)].m; }
  // How much of a behaviour is shown, 0-1: fades over 0.5 s when toggled so
  // switching idle motion on or off never makes the face jump.
  double gain(IdleBehaviour b) const { return gain_[std::size_t(b)]; }

  // Blink statistics, for tests and benchmarks.
  std::uint64_t blinksStarted() const { return blinks_; }
  double lastBlinkWait() const { return lastWait_; }

 private:
  double drawWait();

  int tickHz_;
  std::array<bool, kIdleBehaviourCount> enabled_{true, true, true, true};
  std::array<double, kIdleBehaviourCount> gain_{1, 1, 1, 1};
  std::array<IdleWalk, kIdleChannelCount> walks_;
  std::array<Random, kIdleChannelCount> walkRng_;
  Random blinkRng_;
  BlinkParams blink_;
  double blinkStart_ = -1.0;  // s; < 0 when not blinking
  double nextBlink_ = 0.0;    // s
  double blinkClosure_ = 0.0;
  double lastWait_ = 0.0;
  std::uint64_t blinks_ = 0;
  std::uint64_t walkSteps_ = 0;  // walks step at 60 Hz of simulated time
};

}  // namespace facsrig::core
