// Plays a clip on the controller, tick by tick: while it runs, speech
// borrows the mouth channels (AuController::borrow) and shows the track's
// value for each tick's time; the expression other sources set stays the
// target underneath, and the channels the table does not name (a smile's
// AU6/AU12, blinks) are never touched. At the end, or on stop, it gives the
// channels back and the mouth returns to the expression at its own speed.
// Runs on the simulation thread (or an offline loop); not thread-safe.
#pragma once

#include <cstdint>
#include <memory>

#include "core/au_controller.hpp"
#include "plugins/speech/speech_clip.hpp"

namespace facsrig::plugins::speech {

class SpeechPlayer {
 public:
  // Starts `clip` so that its time 0 is shown by the controller's next tick;
  // replaces a clip that is still playing.
  void start(std::shared_ptr<const SpeechClip> clip, core::AuController& c);
  // Gives the channels back now; false when nothing was playing.
  bool stop(core::AuController& c);
  // Before each tick: borrow the mouth for the time the next tick shows,
  // or give it back after the end.
  void apply(core::AuController& c);

  bool playing() const { return clip_ != nullptr; }
  // Seconds into the clip that the last applied tick shows.
  double time() const { return time_; }
  const SpeechClip* clip() const { return clip_.get(); }
  std::uint64_t finished() const { return finished_; }

 private:
  std::shared_ptr<const SpeechClip> clip_;
  std::uint64_t startTick_ = 0;  // the tick that shows time 0
  double time_ = 0.0;
  std::uint64_t finished_ = 0;
  std::vector<double> values_;
};

}  // namespace facsrig::plugins::speech
