#include "core/idle_motion.hpp"

#include <algorithm>

namespace facsrig::core {

std::string_view idleBehaviourName(IdleBehaviour b) {
  switch (b) {
    case IdleBehaviour::Blink: return "blink";
    case IdleBehaviour::Mouth: return "mouth";
    case IdleBehaviour::Eyelids: return "eyelids";
    case IdleBehaviour::Neck: return "neck";
  }
  return "?";
}

std::string_view idleChannelName(IdleChannel c) {
  switch (c) {
    case IdleChannel::MouthL: return "mouth_L";
    case IdleChannel::MouthR: return "mouth_R";
    case IdleChannel::EyelidL: return "eyelid_L";
    case IdleChannel::EyelidR: return "eyelid_R";
    case IdleChannel::NeckTwist: return "neck_twist";
    case IdleChannel::NeckTilt: return "neck_tilt";
  }
  return "?";
}

IdleBehaviour behaviourOf(IdleChannel c) {
  switch (c) {
    case IdleChannel::MouthL:
    case IdleChannel::MouthR: return IdleBehaviour::Mouth;
    case IdleChannel::EyelidL:
    case IdleChannel::EyelidR: return IdleBehaviour::Eyelids;
    default: return IdleBehaviour::Neck;
  }
}

void IdleWalk::advance(Random& rng) {
  if (!rng.chance(0.8)) return;
  const double p = 1.0 - (a + b * m);
  m += rng.chance(p) ? step : -step;
  m = std::clamp(m, -1.0, 1.0);
}

IdleMotion::IdleMotion(std::uint64_t seed, int tickHz)
    : tickHz_(tickHz),
      // OpenFACS's published walk parameters.
      walks_{IdleWalk{0.5, 0.5, 0.02}, IdleWalk{0.5, 0.5, 0.02},
             IdleWalk{0.8, 0.2, 0.02}, IdleWalk{0.8, 0.2, 0.02},
             IdleWalk{0.6, 0.4, 0.001}, IdleWalk{0.6, 0.4, 0.001}},
      blinkRng_(seed) {
  // One stream per channel, so switching one behaviour off does not change
  // the motion of the others.
  for (std::size_t i = 0; i < walkRng_.size(); ++i)
    walkRng_[i].reseed(seed ^ (0x51ed2701u * (i + 1)));
  nextBlink_ = drawWait();
}

double IdleMotion::drawWait() {
  double w = 0.0;
  do w = blinkRng_.normal(blink_.meanInterval, blink_.sdInterval);
  while (w < blink_.minInterval);
  lastWait_ = w;
  return w;
}

void IdleMotion::tick(std::uint64_t tick) {
  const double dt = 1.0 / tickHz_;
  const double t = double(tick) * dt;
  // Fade behaviours in and out over 0.5 s.
  for (std::size_t i = 0; i < kIdleBehaviourCount; ++i) {
    const double goal = enabled_[i] ? 1.0 : 0.0;
    const double stepGain = dt / 0.5;
    gain_[i] = gain_[i] < goal ? std::min(goal, gain_[i] + stepGain)
                               : std::max(goal, gain_[i] - stepGain);
  }

  // Blink: a started blink always completes; new ones start only when enabled.
  if (blinkStart_ < 0.0 && t >= nextBlink_) {
    if (enabled(IdleBehaviour::Blink)) {
      blinkStart_ = nextBlink_;
      ++blinks_;
    } else {
      nextBlink_ = t + drawWait();
    }
  }
  if (blinkStart_ >= 0.0) {
    const double phase = (t - blinkStart_) / blink_.duration;
    if (phase >= 1.0) {
      blinkClosure_ = 0.0;
      nextBlink_ = blinkStart_ + blink_.duration + drawWait();
      blinkStart_ = -1.0;
    } else {
      blinkClosure_ = phase < 0.5 ? phase * 2.0 : (1.0 - phase) * 2.0;
    }
  }

  // Walks step at 60 Hz of simulated time whatever the tick rate.
  const std::uint64_t due = (tick * 60) / std::uint64_t(tickHz_);
  for (; walkSteps_ < due; ++walkSteps_) {
    for (std::size_t i = 0; i < kIdleChannelCount; ++i) {
      if (enabled(behaviourOf(IdleChannel(i)))) walks_[i].advance(walkRng_[i]);
    }
  }
}

}  // namespace facsrig::core
