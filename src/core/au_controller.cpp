#include "core/au_controller.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/dynamics.hpp"
#include "core/intensity.hpp"
#include "core/limits.hpp"
#include "core/timing_json.hpp"

namespace facsrig::core {

AuController::AuController(ControllerConfig config)
    : config_(config),
      state_(channelCount()),
      supported_(channelCount(), true),
      idle_(config.seed, config.tickHz),
      au45_(*channelByName("AU45")) {
  if (config_.tickHz <= 0) throw std::invalid_argument("tick rate must be positive");
}

void AuController::setSupported(std::vector<bool> supported) {
  if (supported.size() != channelCount()) throw std::invalid_argument("supported mask size");
  supported_ = std::move(supported);
}

std::string AuController::check(const TargetRequest& r) const {
  if (r.speed && !(std::isfinite(*r.speed) && *r.speed >= 0.0 && *r.speed <= 1.0))
    return "speed must be a number in [0, 1]";
  for (const AuValue& v : r.values) {
    if (v.channel >= channelCount()) return "unknown channel";
    if (!(std::isfinite(v.value) && v.value >= 0.0 && v.value <= kMaxIntensity))
      return channel(v.channel).name + ": intensity out of range 0-5";
    if (v.value > 0.0 && !supported_[v.channel])
      return channel(v.channel).name + " is not supported by this face";
  }
  if (r.envelope) {
    const auto& e = *r.envelope;
    for (double s : {e.onset, e.offset})
      if (!validEnvelopeSeconds(s)) return "envelope times must be 0-3600 s";
    if (!std::isfinite(e.apex) || e.apex > kMaxEnvelopeSeconds) return "envelope apex must be at most 3600 s";
  }
  return {};
}

bool AuController::apply(const TargetRequest& r) {
  if (!check(r).empty()) return false;
  if (frozen_) return true;  // accepted, but the face holds
  const double speed = r.speed.value_or(config_.defaultSpeed);
  std::vector<bool>& named = namedScratch_;
  named.assign(channelCount(), false);
  for (const AuValue& v : r.values) {
    named[v.channel] = true;
    setTarget(v.channel, v.value, speed, r.source, r.envelope);
  }
  if (!r.merge) {
    for (ChannelId c = 0; c < channelCount(); ++c)
      if (!named[c]) setTarget(c, 0.0, speed, r.source, std::nullopt);
  }
  return true;
}

void AuController::setTarget(ChannelId c, double value, double speed, SourceId source,
                             const std::optional<TargetRequest::Timing>& timing) {
  ChannelState& s = state_[c];
  const bool changed = s.target != value || s.speed != speed || timing || s.envelope;
  s.owner = source;
  s.speed = speed;
  s.fraction = perTickFraction(speed, config_.tickHz);
  if (timing) {
    Envelope e;
    e.start = s.current;
    e.peak = value;
    e.rest = 0.0;
    e.onset = timing->onset;
    e.apex = timing->apex;
    e.offset = timing->offset;
    e.easing = timing->easing;
    e.startTick = tick_;
    s.envelope = e;
  } else {
    s.envelope.reset();  // a plain set replaces a running envelope
  }
  s.target = value;
  if (changed) notify({tick_, c, value, speed, source, timing});
}

void AuController::reset(std::optional<double> speed, SourceId source) {
  frozen_ = false;  // a reset always unfreezes: neutral means neutral
  apply(TargetRequest{{}, speed, false, source, std::nullopt});
}

void AuController::release(SourceId source, std::optional<double> speed) {
  const double s = speed.value_or(config_.defaultSpeed);
  for (ChannelId c = 0; c < channelCount(); ++c) {
    if (state_[c].owner == source && (state_[c].target != 0.0 || state_[c].envelope))
      setTarget(c, 0.0, s, source, std::nullopt);
  }
}

void AuController::borrow(ChannelId c, double value) {
  if (frozen_ || c >= channelCount() || !supported_[c]) return;
  state_[c].lent = std::clamp(std::isfinite(value) ? value : 0.0, 0.0, kMaxIntensity);
}

void AuController::giveBack(ChannelId c) {
  if (c < channelCount()) state_[c].lent.reset();
}

void AuController::setFrozen(bool frozen) {
  if (frozen && !frozen_) {
    // Hold what is shown now, not where it was heading.
    for (ChannelId c = 0; c < channelCount(); ++c) {
      ChannelState& s = state_[c];
      s.lent.reset();
      s.envelope.reset();
      if (s.target != s.current) {
        s.target = s.current;
        notify({tick_, c, s.target, s.speed, s.owner, std::nullopt});
      }
    }
  }
  frozen_ = frozen;
}

void AuController::tick() {
  ++tick_;
  idle_.tick(tick_);
  for (ChannelId c = 0; c < channelCount(); ++c) {
    ChannelState& s = state_[c];
    if (s.envelope) {
      bool done = false;
      const double v = s.envelope->valueAtTick(tick_ - s.envelope->startTick, config_.tickHz, &done);
      s.current = s.lent.value_or(v);
      if (done) {
        s.target = s.envelope->rest;
        s.envelope.reset();
        notify({tick_, c, s.target, s.speed, s.owner, std::nullopt});
      }
      continue;
    }
    s.current = s.lent ? *s.lent : approach(s.current, s.target, s.fraction);
  }
}

double AuController::output(ChannelId c) const {
  const double v = state_[c].current;
  if (c == au45_) return std::min(kMaxIntensity, v + kMaxIntensity * idle_.blinkClosure());
  return v;
}

FaceState AuController::snapshot() const {
  FaceState f;
  snapshot(f);
  return f;
}

void AuController::snapshot(FaceState& f) const {
  const std::size_t n = channelCount();
  f.tick = tick_;
  f.target.resize(n);
  f.current.resize(n);
  f.output.resize(n);
  for (ChannelId c = 0; c < n; ++c) {
    f.target[c] = state_[c].target;
    f.current[c] = state_[c].current;
    f.output[c] = output(c);
  }
  for (std::size_t i = 0; i < kIdleChannelCount; ++i) f.idleValue[i] = idle_.walkValue(IdleChannel(i));
  for (std::size_t i = 0; i < kIdleBehaviourCount; ++i) {
    f.idleGain[i] = idle_.gain(IdleBehaviour(i));
    f.idleEnabled[i] = idle_.enabled(IdleBehaviour(i));
  }
}

}  // namespace facsrig::core
