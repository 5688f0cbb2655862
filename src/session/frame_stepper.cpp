#include "session/frame_stepper.hpp"

#include <algorithm>
#include <cmath>

namespace facsrig::session {

namespace {
// Frame times are k / fps exactly; the epsilon keeps k * tickHz / fps = 2.0000000001 from
// becoming tick 2 when it is meant to be exactly 2 ticks (and 1.9999999 from becoming 1).
constexpr double kEps = 1e-9;
}  // namespace

std::uint64_t frameCount(double duration, double fps) {
  const double n = std::ceil(std::max(0.0, duration) * fps - kEps);
  return std::max<std::uint64_t>(1, std::uint64_t(std::max(0.0, n)));
}

std::uint64_t tickOfFrame(std::uint64_t frame, double fps, int tickHz) {
  return std::uint64_t(std::floor(double(frame) * tickHz / fps + kEps));
}

FrameStepper::FrameStepper(core::AuController& face, TimelinePlayer& player, double fps)
    : FrameStepper(face, player, fps, frameCount(player.timeline().duration(), fps)) {}

FrameStepper::FrameStepper(core::AuController& face, TimelinePlayer& player, double fps, std::uint64_t frames)
    : face_(face), player_(player), fps_(fps), frames_(frames), start_(face.tickCount()) {
  player_.start(start_);
}

bool FrameStepper::next(core::FaceState& out) {
  if (next_ >= frames_) return false;
  const std::uint64_t target = start_ + tickOfFrame(next_, fps_, face_.config().tickHz);
  for (;;) {
    player_.step(face_);  // rows due at this tick, before it is simulated
    if (face_.tickCount() >= target) break;
    face_.tick();
  }
  face_.snapshot(out);
  ++next_;
  return true;
}

}  // namespace facsrig::session
