#include "session/timeline_render.hpp"

#include <chrono>
#include <utility>

namespace facsrig::session {

bool renderTimeline(FrameStepper& frames, const FrameRenderer& render, FrameSink& sink, ProgressBar* progress,
                    TimelineRenderStats* stats, std::string* error) {
  const auto start = std::chrono::steady_clock::now();
  core::FaceState state, next;
  image::Image image;
  std::uint64_t done = 0;
  for (bool have = frames.next(state); have;) {
    const bool more = frames.next(next);
    std::string e;
    if (!render(state, more ? &next : nullptr, image, &e) || !sink.write(image, &e)) {
      if (progress) progress->finish();
      if (error) *error = "frame " + std::to_string(done) + ": " + e;
      return false;
    }
    ++done;
    if (progress) progress->update(done);
    std::swap(state, next);
    have = more;
  }
  if (progress) progress->finish();
  if (!sink.finish(error)) return false;
  if (stats) {
    stats->frames = done;
    stats->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return true;
}

}  // namespace facsrig::session
