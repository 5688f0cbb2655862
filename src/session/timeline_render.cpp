#include "session/timeline_render.hpp"

#include <chrono>

namespace facsrig::session {

bool renderTimeline(FrameStepper& frames, const FrameRenderer& render, FrameSink& sink, ProgressBar* progress,
                    TimelineRenderStats* stats, std::string* error) {
  const auto start = std::chrono::steady_clock::now();
  core::FaceState state;
  image::Image image;
  std::uint64_t done = 0;
  while (frames.next(state)) {
    std::string e;
    if (!render(state, image, &e) || !sink.write(image, &e)) {
      if (progress) progress->finish();
      if (error) *error = "frame " + std::to_string(done) + ": " + e;
      return false;
    }
    ++done;
    if (progress) progress->update(done);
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
