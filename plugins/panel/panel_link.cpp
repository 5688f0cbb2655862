#include "plugins/panel/panel_link.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "session/recorder.hpp"
#include "runtime/rig_runtime.hpp"
#include "session/timeline_player.hpp"

namespace facsrig::plugins::panel {

PanelLink::PanelLink(runtime::RigRuntime& rig) : rig_(rig), source_(rig.registerSource("panel")) {
  core::AuController& face = rig.controllerForSetup();
  face.addObserver([this](const core::TargetChange& c) {
    if (recorder_) recorder_->observe(c);
  });
  rig.addFrameObserver([this](const core::FaceState& f) {
    if (!recorder_) return;
    recorder_->flush(f.tick);
    std::lock_guard lock(mutex_);
    status_.recordRows = recorder_->rowsWritten();
  });
  rig.addTickHook([this](core::AuController& c) { stepPlayback(c); });
  rig.deviceReadings().watch();  // the devices plug-in publishes its controls for the panel
}

PanelLink::~PanelLink() {
  // The rig has stopped: close a recording still running at the last tick.
  if (recorder_) recorder_->close(rig_.latest().tick);
}

void PanelLink::setError(const std::string& e) {
  if (errorLog_.allow()) core::logWarn("panel: " + e);
  std::lock_guard lock(mutex_);
  status_.lastError = e;
}

void PanelLink::send(const nlohmann::json& command) {
  {
    std::lock_guard lock(mutex_);
    ++status_.commands;
  }
  rig_.post([this, text = command.dump()](core::AuController&) {
    // A deferred reply (speech's "say") is checked when it comes, like one sent now.
    const core::Api::LaterRoute later = [this, text] { return [this, text](std::string reply) { checkReply(reply, text); }; };
    if (const auto reply = rig_.api().handle(text, {source_, &later})) checkReply(*reply, text);
  });
}

void PanelLink::checkReply(const std::string& reply, const std::string& request) {
  const auto r = nlohmann::json::parse(reply, nullptr, false);
  if (r.is_object() && r.value("ok", false) == false)
    setError(r.value("error", std::string("refused")) + " (" + request.substr(0, 80) + ")");
}

void PanelLink::startRecording(const std::string& path) {
  rig_.post([this, path](core::AuController& c) {
    if (recorder_) return;
    std::string error;
    recorder_ = session::Recorder::create(path, c.config().tickHz, c.tickCount(), &error);
    if (!recorder_) return setError(error);
    recorder_->setSourceNames([this](core::SourceId id) { return rig_.sourceName(id); });
    core::logInfo("panel: recording AU target changes to " + path);
    std::lock_guard lock(mutex_);
    status_.recording = true;
    status_.recordPath = path;
    status_.recordRows = 0;
    status_.recordResult.clear();
  });
}

void PanelLink::stopRecording() {
  rig_.post([this](core::AuController& c) {
    if (!recorder_) return;
    const bool ok = recorder_->close(c.tickCount());
    const std::string result = ok ? "recorded " + std::to_string(recorder_->rowsWritten()) + " rows to " + recorder_->path()
                                  : "recording " + recorder_->path() + " is incomplete: " + recorder_->error();
    core::logInfo("panel: " + result);
    recorder_.reset();
    std::lock_guard lock(mutex_);
    status_.recording = false;
    status_.recordResult = result;
  });
}

void PanelLink::play(const session::Timeline& timeline) {
  // Built here, on the main thread: the simulation thread only swaps it in.
  auto shared = std::make_shared<const session::Timeline>(timeline);
  const int hz = rig_.controllerForSetup().config().tickHz;  // fixed at construction
  auto player = std::make_shared<session::TimelinePlayer>(*shared, hz, rig_.registerSource("timeline:" + timeline.name));
  rig_.post([this, shared, player](core::AuController& c) mutable {
    timeline_ = std::move(shared);
    player_ = std::make_unique<session::TimelinePlayer>(std::move(*player));
    player_->start(c.tickCount());
    paused_ = false;
    std::lock_guard lock(mutex_);
    status_.loaded = true;
    status_.playing = true;
    status_.duration = timeline_->duration();
    status_.position = 0.0;
  });
}

void PanelLink::pause(bool paused) {
  rig_.post([this, paused](core::AuController& c) {
    if (!player_ || paused == paused_) return;
    const std::uint64_t now = c.tickCount();
    if (paused) pausedAt_ = now - player_->startTick().value_or(now);
    else player_->start(now - pausedAt_);  // the rows not yet played keep their times
    paused_ = paused;
    std::lock_guard lock(mutex_);
    status_.playing = !paused;
  });
}

void PanelLink::seek(double seconds) {
  rig_.post([this, seconds](core::AuController& c) {
    if (!timeline_) return;
    const int hz = c.config().tickHz;
    const std::uint64_t at = session::tickOf(std::max(0.0, std::min(seconds, timeline_->duration())), hz);
    // A fresh player replays every row up to the new place, so targets are as
    // if it had played there (backwards too). Rare: on the scrub's release.
    player_ = std::make_unique<session::TimelinePlayer>(*timeline_, hz, rig_.registerSource("timeline:" + timeline_->name));
    const std::uint64_t now = c.tickCount();
    player_->start(now >= at ? now - at : 0);
    player_->step(c);
    pausedAt_ = at;
    std::lock_guard lock(mutex_);
    status_.position = double(at) / hz;
  });
}

void PanelLink::stopPlayback() {
  rig_.post([this](core::AuController& c) {
    if (player_) c.release(rig_.registerSource("timeline:" + timeline_->name));
    player_.reset();
    timeline_.reset();
    std::lock_guard lock(mutex_);
    status_.loaded = status_.playing = false;
    status_.position = status_.duration = 0.0;
  });
}

void PanelLink::stepPlayback(core::AuController& c) {
  if (!player_ || paused_) return;
  player_->step(c);
  const int hz = c.config().tickHz;
  const std::uint64_t now = c.tickCount(), start = player_->startTick().value_or(now);
  const bool done = player_->finished(now);
  std::lock_guard lock(mutex_);
  status_.position = std::min(double(now - start) / hz, status_.duration);
  if (done) {
    status_.playing = false;
    paused_ = true;
    pausedAt_ = now - start;
  }
}

PanelLink::Status PanelLink::status() const {
  std::lock_guard lock(mutex_);
  return status_;
}

}  // namespace facsrig::plugins::panel
