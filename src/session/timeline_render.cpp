#include "session/timeline_render.hpp"

#include <chrono>

namespace facsrig::session {

bool renderTimeline(FrameStepper& frames, const FramePipe& render, FrameSink& sink, ProgressBar* progress,
                    TimelineRenderStats* stats, std::string* error) {
  const auto start = std::chrono::steady_clock::now();
  core::FaceState state;
  std::uint64_t done = 0;  // frames written; the next to come out of the pipe is frame `done`
  const FrameDone write = [&](const image::Image& image, std::string* e) {
    if (!sink.write(image, e)) return false;
    ++done;
    if (progress) progress->update(done);
    return true;
  };
  std::string e;
  bool ok = true;
  while (ok && frames.next(state)) ok = render.push(state, write, &e);
  if (ok) ok = render.drain(write, &e);
  if (progress) progress->finish();
  if (!ok) {
    if (error) *error = "frame " + std::to_string(done) + ": " + e;
    return false;
  }
  if (!sink.finish(error)) return false;
  if (stats) {
    stats->frames = done;
    stats->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return true;
}

bool renderTimeline(FrameStepper& frames, const FrameRenderer& render, FrameSink& sink, ProgressBar* progress,
                    TimelineRenderStats* stats, std::string* error) {
  image::Image image;
  const FramePipe oneAtATime{
      [&](const core::FaceState& state, const FrameDone& done, std::string* e) {
        return render(state, image, e) && done(image, e);
      },
      [](const FrameDone&, std::string*) { return true; }};
  return renderTimeline(frames, oneAtATime, sink, progress, stats, error);
}

}  // namespace facsrig::session
