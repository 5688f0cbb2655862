// The panel's road into the engine. Everything the panel changes goes
// through the JSON command layer of the UDP API (Api::handle with the panel as caller) as the named
// source "panel", posted to the simulation thread, so pads, UDP scripts and
// the panel work together and `get` shows what the panel did. Recording and
// timeline playback run there too (a target observer, a tick hook). Methods
// are called on the main thread (the window); nothing here waits for a tick.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <nlohmann/json_fwd.hpp>
#include <string>

#include "core/au_controller.hpp"
#include "core/log.hpp"
#include "session/timeline.hpp"

namespace facsrig::runtime {
class RigRuntime;
}
namespace facsrig::session {
class Recorder;
class TimelinePlayer;
}

namespace facsrig::plugins::panel {

class PanelLink {
 public:
  // Registers the "panel" source, the recorder's observers and the player's
  // tick hook; before rig.start().
  explicit PanelLink(runtime::RigRuntime& rig);
  ~PanelLink();

  runtime::RigRuntime& rig() { return rig_; }
  core::SourceId source() const { return source_; }

  // One API command ({"cmd":"set",...}), run as the panel on the next tick.
  void send(const nlohmann::json& command);

  // Recording every target change (any source) to a new timeline file.
  void startRecording(const std::string& path);
  void stopRecording();

  // Playback of a loaded timeline or OpenFace performance as "timeline:NAME".
  void play(const session::Timeline& timeline);  // from the start
  void pause(bool paused);
  void seek(double seconds);            // jumps: applies the rows up to there
  void stopPlayback();

  // What the panel shows; a copy, any time.
  struct Status {
    std::string lastError;       // the last refused command or file problem
    std::uint64_t commands = 0;  // sent by the panel
    bool recording = false;
    std::string recordPath;
    std::uint64_t recordRows = 0;
    std::string recordResult;    // "recorded N rows to X" after stop
    bool loaded = false, playing = false;
    double position = 0.0, duration = 0.0;  // seconds
  };
  Status status() const;

 private:
  void setError(const std::string& e);
  void checkReply(const std::string& reply, const std::string& request);
  void stepPlayback(core::AuController& c);  // simulation thread

  runtime::RigRuntime& rig_;
  core::SourceId source_;
  // Owned by the simulation thread once the rig runs (changed only in posted actions).
  std::unique_ptr<session::Recorder> recorder_;
  std::unique_ptr<session::TimelinePlayer> player_;
  std::shared_ptr<const session::Timeline> timeline_;
  bool paused_ = false;
  std::uint64_t pausedAt_ = 0;  // ticks into the timeline

  mutable std::mutex mutex_;
  Status status_;
  core::LogLimiter errorLog_;
};

}  // namespace facsrig::plugins::panel
