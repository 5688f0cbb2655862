#include "input/mapping_engine.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "input/gamepad_controls.hpp"
#include "core/intensity.hpp"
#include "core/presets.hpp"

namespace facsrig::input {
namespace {
constexpr double kPickup = 0.05;     // intensity units: close enough to take a channel over
constexpr double kPressed = 0.5;     // drive at which a control counts as pressed
}  // namespace

MappingEngine::MappingEngine(const Mapping& mapping, core::SourceId source, int tickHz)
    : mapping_(mapping), source_(source), tickHz_(tickHz), bank_(mapping.initialBank),
      out_(core::channelCount(), 0.0), lastSent_(core::channelCount(), 0.0), engaged_(core::channelCount(), false),
      prevValue_(core::channelCount(), 0.0), fresh_(core::channelCount(), false) {
  auto addControl = [&](std::string name, bool bipolar) {
    controlIndex_.emplace(std::move(name), value_.size());
    value_.push_back(0.0);
    bipolar_.push_back(bipolar);
  };
  if (mapping.kind == DeviceKind::Gamepad) {
    for (auto n : gamepadAxes()) addControl(std::string(n), gamepadControlShape(n) == ControlShape::Bipolar);
    for (auto n : gamepadButtons()) addControl(std::string(n), false);
  } else {
    for (const HidField& f : mapping.fields) addControl(f.name, f.bipolar);
    for (const HidReportLayout& r : mapping.reports) {
      auto& list = reportFields_.emplace_back();
      for (const HidField& f : mapping.fields)
        if (f.report == r.id) list.emplace_back(&f, controlIndex_.at(f.name));
    }
  }
  const std::size_t n = value_.size();
  known_.assign(n, mapping.kind == DeviceKind::Gamepad);
  live_.assign(core::channelCount(), false);
  pressed_.assign(n, false);
  latched_.assign(n, false);
  globalActions_.resize(n);
  for (const Action& a : mapping.actions) globalActions_[controlIndex_.at(a.control)].push_back(&a);

  for (const Bank& b : mapping.banks) {
    BankState& s = banks_.emplace_back();
    std::vector<core::ChannelId> ch;
    for (const Binding& x : b.bindings) {
      s.bindingControl.push_back(controlIndex_.at(x.control));
      for (const AuDrive& d : x.drives) ch.push_back(d.channel);
    }
    s.binding.resize(b.bindings.size());
    for (const Wheel& w : b.wheels) {
      s.wheelControls.emplace_back(controlIndex_.at(w.x), controlIndex_.at(w.y));
      for (const WheelPoint& p : w.points)
        for (const core::AuValue& v : p.levels) ch.push_back(v.channel);
    }
    s.wheel.resize(b.wheels.size());
    if (b.modify) {
      if (b.modify->intensity) s.intensityControl = controlIndex_.at(b.modify->intensity->control);
      for (const std::string& e : b.modify->emotions)
        for (const core::AuValue& v : core::presetValues(*core::findPreset(e), 5.0)) ch.push_back(v.channel);
    }
    std::sort(ch.begin(), ch.end());
    ch.erase(std::unique(ch.begin(), ch.end()), ch.end());
    s.channels = std::move(ch);
    s.actions.resize(n);
    for (const Action& a : b.actions) s.actions[controlIndex_.at(a.control)].push_back(&a);
  }
  if (bank().modify) emotion_ = bank().modify->emotion;
  request_.merge = true;
  request_.source = source_;
}

void MappingEngine::setControl(std::string_view control, double value) {
  auto it = controlIndex_.find(std::string(control));
  if (it == controlIndex_.end()) {
    ++stats_.unknownControls;
    return;
  }
  ++stats_.events;
  setControlIndex(it->second, value);
}

void MappingEngine::setControlIndex(std::size_t i, double value) {
  if (!std::isfinite(value)) return;
  value_[i] = value;
  known_[i] = true;
  // Presses are caught here, not at the tick, so a tap shorter than a tick still counts.
  const double drive = bipolar_[i] ? std::abs(value) : value;
  const bool down = pressed_[i] ? drive >= kPressed * 0.8 : drive >= kPressed;  // hysteresis against chatter
  if (down == pressed_[i]) return;
  pressed_[i] = down;
  if (down) latched_[i] = !latched_[i];
  for (const Action* a : globalActions_[i])
    if (down || (a->kind == Action::Kind::Freeze && a->whileHeld)) pending_.push_back({a, down});
  for (const Action* a : banks_[bank_].actions[i])
    if (down || (a->kind == Action::Kind::Freeze && a->whileHeld)) pending_.push_back({a, down});
}

MappingEngine::ReportResult MappingEngine::onReport(std::span<const std::uint8_t> report) {
  std::size_t layout = mapping_.reports.size();
  if (!mapping_.reports.empty() && mapping_.reports.front().id == 0) {
    layout = 0;
  } else if (!report.empty()) {
    for (std::size_t i = 0; i < mapping_.reports.size(); ++i)
      if (mapping_.reports[i].id == report[0]) layout = i;
  } else {
    ++stats_.shortReports;
    return ReportResult::Short;
  }
  if (layout == mapping_.reports.size()) {
    ++stats_.unknownReports;
    return ReportResult::UnknownId;
  }
  if (report.size() < std::size_t(mapping_.reports[layout].size)) {
    ++stats_.shortReports;
    return ReportResult::Short;
  }
  ++stats_.reports;
  ++stats_.events;
  for (const auto& [f, idx] : reportFields_[layout])
    if (auto raw = extractRaw(*f, report)) setControlIndex(idx, normaliseField(*f, *raw));
  return ReportResult::Ok;
}

double MappingEngine::controlValue(const Binding& b, std::size_t control) const {
  if (b.shaping.latch) return shapeValue(b.shaping, latched_[control] ? 1.0 : 0.0, false);
  return shapeValue(b.shaping, value_[control], bipolar_[control]);
}

void MappingEngine::forgetWrites() {
  std::fill(engaged_.begin(), engaged_.end(), false);
  std::fill(fresh_.begin(), fresh_.end(), true);
}

void MappingEngine::switchBank(std::size_t to, core::AuController& c) {
  if (to == bank_) return;
  if (bank().releaseOnLeave) {
    core::TargetRequest r{{}, mapping_.releaseSpeed, true, source_, std::nullopt};
    for (core::ChannelId ch : banks_[bank_].channels)
      if (c.owner(ch) == source_ && c.target(ch) != 0.0) r.values.push_back({ch, 0.0});
    if (!r.values.empty() && c.apply(r)) ++stats_.requests;
    for (core::ChannelId ch : banks_[bank_].channels) lastSent_[ch] = 0.0;
  }
  // Kept channels stay where they are until the new bank's controls reach them.
  forgetWrites();
  for (auto& s : banks_[to].binding) s.clear();
  for (auto& s : banks_[to].wheel) s.clear();
  banks_[to].intensity.clear();
  bank_ = to;
  if (bank().modify && emotion_.empty()) emotion_ = bank().modify->emotion;
  if (bank().modify && std::find(bank().modify->emotions.begin(), bank().modify->emotions.end(), emotion_) == bank().modify->emotions.end())
    emotion_ = bank().modify->emotion;
}

void MappingEngine::execute(const Action& a, bool pressed, core::AuController& c) {
  ++stats_.actions;
  switch (a.kind) {
    case Action::Kind::Neutral:
      c.reset(mapping_.speed, source_);
      std::fill(lastSent_.begin(), lastSent_.end(), 0.0);
      forgetWrites();
      std::fill(latched_.begin(), latched_.end(), false);
      for (auto& b : banks_) {
        for (auto& s : b.binding) s.clear();
        for (auto& s : b.wheel) s.clear();
        b.intensity.clear();
      }
      break;
    case Action::Kind::Preset: {
      const core::Preset* p = core::findPreset(a.preset);
      core::TargetRequest r{presetValues(*p, a.intensity), p->speed.value_or(mapping_.speed), false, source_, std::nullopt};
      // A face that lacks some preset AUs still shows the rest.
      std::erase_if(r.values, [&](const core::AuValue& v) { return !c.supported(v.channel); });
      if (c.apply(r)) ++stats_.requests;
      forgetWrites();
      break;
    }
    case Action::Kind::Freeze:
      c.setFrozen(a.whileHeld ? pressed : !c.frozen());
      forgetWrites();
      break;
    case Action::Kind::Idle: {
      const bool anyOn = std::any_of(a.idle.begin(), a.idle.end(), [&](core::IdleBehaviour b) { return c.idle().enabled(b); });
      for (core::IdleBehaviour b : a.idle) c.idle().setEnabled(b, !anyOn);
      break;
    }
    case Action::Kind::Bank: switchBank(a.bank, c); break;
    case Action::Kind::NextBank: switchBank((bank_ + 1) % mapping_.banks.size(), c); break;
    case Action::Kind::PreviousBank:
      switchBank((bank_ + mapping_.banks.size() - 1) % mapping_.banks.size(), c);
      break;
    case Action::Kind::Emotion: emotion_ = a.emotion; break;
  }
}

// A hold keeps what it has shown. Not taken over yet (switched into its bank
// with the control up, say), its peak was never written: when the control
// is back at rest, the peak goes, so the control at rest picks the channel
// up like any control would. A peak the face still shows (after a freeze)
// stays and picks the channel up at once.
void MappingEngine::dropUnshownHold(const Binding& x, ShapingState& st, std::size_t control, const core::AuController& c) {
  if (st.peak == 0.0 || controlValue(x, control) > 0.0) return;
  for (const AuDrive& d : x.drives) {
    if (engaged_[d.channel]) return;
    if (std::abs(c.target(d.channel) - std::clamp(d.atRest + (d.atFull - d.atRest) * st.peak, 0.0, core::kMaxIntensity)) <= kPickup)
      return;
  }
  st.peak = 0.0;
  st.away = false;
}

void MappingEngine::tick(core::AuController& c) {
  // Actions of a bank left in this tick still run: they were pressed in it.
  for (std::size_t i = 0; i < pending_.size(); ++i) execute(*pending_[i].action, pending_[i].pressed, c);
  pending_.clear();

  const Bank& b = bank();
  BankState& s = banks_[bank_];
  for (core::ChannelId ch : s.channels) out_[ch] = 0.0, live_[ch] = false;
  driveBindings(b, s, c);
  driveWheels(b, s);
  driveModify(b, s);
  // Frozen: the face holds; the device picks channels up again afterwards.
  if (c.frozen()) {
    forgetWrites();
    return;
  }
  sendChanged(s, c);
}

// Direct bindings: each control's shaped value between its drives' rest and full.
void MappingEngine::driveBindings(const Bank& b, BankState& s, const core::AuController& c) {
  for (std::size_t i = 0; i < b.bindings.size(); ++i) {
    const Binding& x = b.bindings[i];
    const std::size_t control = s.bindingControl[i];
    if (!known_[control] && !x.shaping.latch) continue;
    if (x.shaping.hold) dropUnshownHold(x, s.binding[i], control, c);
    const double m = shapeTick(x.shaping, s.binding[i], controlValue(x, control), tickHz_);
    for (const AuDrive& d : x.drives) out_[d.channel] += d.atRest + (d.atFull - d.atRest) * m, live_[d.channel] = true;
  }
}

// Emotion wheels: the stick's angle blends the two neighbouring emotions, its
// distance from the centre scales them.
void MappingEngine::driveWheels(const Bank& b, BankState& s) {
  for (std::size_t i = 0; i < b.wheels.size(); ++i) {
    const Wheel& w = b.wheels[i];
    if (!known_[s.wheelControls[i].first] || !known_[s.wheelControls[i].second]) continue;
    for (const WheelPoint& p : w.points)
      for (const core::AuValue& v : p.levels) live_[v.channel] = true;
    const double x = value_[s.wheelControls[i].first];
    const double y = value_[s.wheelControls[i].second] * (w.yDown ? -1.0 : 1.0);
    const double r = std::min(1.0, std::hypot(x, y));
    const double m = shapeTick(w.shaping, s.wheel[i], shapeValue(w.shaping, r, false), tickHz_);
    if (m <= 0.0) continue;
    double angle = std::atan2(y, x) * 180.0 / std::numbers::pi;
    if (angle < 0.0) angle += 360.0;
    // The two points either side of the angle, wrapping around 360.
    const auto& pts = w.points;
    std::size_t hi = 0;
    while (hi < pts.size() && pts[hi].angle <= angle) ++hi;
    const WheelPoint& a = pts[(hi + pts.size() - 1) % pts.size()];
    const WheelPoint& bpt = pts[hi % pts.size()];
    double span = bpt.angle - a.angle, off = angle - a.angle;
    if (span <= 0.0) span += 360.0;
    if (off < 0.0) off += 360.0;
    const double t = std::clamp(off / span, 0.0, 1.0);
    const double scale = m * w.intensity / core::kMaxIntensity;
    for (const core::AuValue& v : a.levels) out_[v.channel] += scale * (1.0 - t) * v.value;
    for (const core::AuValue& v : bpt.levels) out_[v.channel] += scale * t * v.value;
  }
}

// Emotion-modify mode: the chosen emotion at the intensity control's level.
void MappingEngine::driveModify(const Bank& b, BankState& s) {
  if (!b.modify || (b.modify->intensity && !known_[s.intensityControl])) return;
  for (const std::string& e : b.modify->emotions)
    for (const core::AuValue& v : core::presetValues(*core::findPreset(e), 5.0)) live_[v.channel] = true;
  double factor = 1.0;
  if (b.modify->intensity) {
    const Binding& ib = *b.modify->intensity;
    factor = shapeTick(ib.shaping, s.intensity, controlValue(ib, s.intensityControl), tickHz_);
  }
  for (const core::AuValue& v : core::presetValues(*core::findPreset(emotion_), 5.0)) out_[v.channel] += factor * v.value;
}

// Writes the channels whose value changed, taking over softly: a channel
// someone else wrote is taken again once the controls reach or cross its target.
void MappingEngine::sendChanged(const BankState& s, core::AuController& c) {
  request_.values.clear();
  for (core::ChannelId ch : s.channels) {
    if (!c.supported(ch) || !live_[ch]) continue;
    const double v = std::clamp(out_[ch], 0.0, core::kMaxIntensity);
    const double prev = fresh_[ch] ? v : prevValue_[ch];
    fresh_[ch] = false;
    prevValue_[ch] = v;
    if (engaged_[ch] && (c.owner(ch) != source_ || std::abs(c.target(ch) - lastSent_[ch]) > 1e-9))
      engaged_[ch] = false;  // someone else wrote it since
    if (!engaged_[ch]) {
      const double t = c.target(ch);
      if (!(t >= std::min(prev, v) - kPickup && t <= std::max(prev, v) + kPickup)) continue;
      engaged_[ch] = true;
      lastSent_[ch] = t;
    }
    if (v != lastSent_[ch]) {
      request_.values.push_back({ch, v});
      lastSent_[ch] = v;
    }
  }
  if (request_.values.empty()) return;
  request_.speed = mapping_.speed;
  if (c.apply(request_)) ++stats_.requests;
}

std::vector<core::ChannelId> MappingEngine::unsupported(const core::AuController& c) const {
  std::vector<core::ChannelId> out;
  for (const BankState& b : banks_)
    for (core::ChannelId ch : b.channels)
      if (!c.supported(ch) && std::find(out.begin(), out.end(), ch) == out.end()) out.push_back(ch);
  std::sort(out.begin(), out.end());
  return out;
}

void MappingEngine::release(core::AuController& c) {
  c.release(source_, mapping_.releaseSpeed);
  forgetWrites();
}

}  // namespace facsrig::input
