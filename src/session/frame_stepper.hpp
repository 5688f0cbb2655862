// Offline stepping: drives a controller through a timeline and yields the
// exact FaceState of every output frame, so rendering is a thin last step.
//
// Frame k shows time k / fps: the simulation has run floor(k * tickHz / fps)
// ticks (the latest tick at or before that time) and every row due by then
// has been applied. A timeline of duration D gives ceil(D * fps) frames
// (times 0 .. D excluded; at least one), so 2 s at 30 fps is frames 0..59.
#pragma once

#include <cstdint>

#include "session/timeline_player.hpp"

namespace facsrig::session {

// Number of frames of a timeline `duration` seconds long at `fps`.
std::uint64_t frameCount(double duration, double fps);
// The simulation tick (from the start) that frame k shows.
std::uint64_t tickOfFrame(std::uint64_t frame, double fps, int tickHz);

class FrameStepper {
 public:
  // `face` should start neutral (a fresh controller); its config gives the tick rate.
  FrameStepper(core::AuController& face, TimelinePlayer& player, double fps);
  // A fixed number of frames whatever the timeline's length (`render --frames`).
  FrameStepper(core::AuController& face, TimelinePlayer& player, double fps, std::uint64_t frames);

  std::uint64_t frames() const { return frames_; }
  // Stops after at most n frames (render --frames with a timeline).
  void limit(std::uint64_t n) { frames_ = n < frames_ ? n : frames_; }
  std::uint64_t nextFrame() const { return next_; }
  // Steps to the next frame and copies its state; false after the last frame.
  bool next(core::FaceState& out);

 private:
  core::AuController& face_;
  TimelinePlayer& player_;
  double fps_;
  std::uint64_t frames_, next_ = 0, start_;
};

}  // namespace facsrig::session
