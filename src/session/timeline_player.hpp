// Plays a timeline into an AuController from the fixed tick: a row at time t
// is applied when the controller's tick count is start + round(t * tickHz),
// before that tick is simulated, so the row's targets hold from then on and
// the currents start moving on the next tick. Rows on the same tick apply in
// file order. Runs on the simulation thread (a RigRuntime tick hook) or in a
// plain loop (offline rendering, tests).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "session/timeline.hpp"

namespace facsrig::session {

// The SourceId of timeline playback ("TL"), distinct from the API (0) and devices.
inline constexpr core::SourceId kTimelineSource = 0x544C;

class TimelinePlayer {
 public:
  TimelinePlayer(Timeline timeline, int tickHz, core::SourceId source = kTimelineSource);

  // Applies every row due at or before the controller's present tick. The
  // first call fixes the start (tick 0 of the timeline) unless start() was called.
  void step(core::AuController& face);
  void start(std::uint64_t controllerTick) { start_ = controllerTick; }
  // Called for a row's say event on the row's tick, after its AUs are applied
  // (the speech plug-in starts the utterance). Without one, say events are ignored.
  void onSay(std::function<void(const TimelineRow&)> handler) { onSay_ = std::move(handler); }

  // True once every row has been applied and the end (the last row's time) reached.
  bool finished(std::uint64_t controllerTick) const;
  std::uint64_t endTick() const { return endTick_; }  // relative to the start
  std::optional<std::uint64_t> startTick() const { return start_; }
  std::size_t rowsApplied() const { return next_; }
  // Rows the face refused (unsupported channel), as "file:line: reason".
  const std::vector<std::string>& refused() const { return refused_; }
  const Timeline& timeline() const { return timeline_; }

 private:
  Timeline timeline_;
  std::vector<std::uint64_t> rowTicks_;
  int tickHz_;
  core::SourceId source_;
  std::optional<std::uint64_t> start_;
  std::size_t next_ = 0;
  std::uint64_t endTick_;
  std::vector<std::string> refused_;
  std::function<void(const TimelineRow&)> onSay_;
};

}  // namespace facsrig::session
