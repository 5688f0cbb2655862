// Offline rendering of a timeline, renderer-agnostic: steps the face frame by
// frame (FrameStepper), hands each FaceState to a renderer callback (the
// OSMesa OffscreenRenderer in `facsrig render --timeline`) and writes the
// images to a FrameSink, with a progress bar.
#pragma once

#include <functional>
#include <string>

#include "session/frame_sink.hpp"
#include "session/frame_stepper.hpp"
#include "session/progress_bar.hpp"

namespace facsrig::session {

// Renders `state` into `out`. `next` is the state of the frame after it
// (null for the last frame): a renderer may start on it early (the
// OffscreenRenderer blends its morph targets while this frame is drawn).
using FrameRenderer =
    std::function<bool(const core::FaceState& state, const core::FaceState* next, image::Image& out, std::string* error)>;

struct TimelineRenderStats {
  std::uint64_t frames = 0;
  double seconds = 0.0;  // wall time
};

// Renders every frame of the stepper into `sink` (and finishes it), stepping
// one frame ahead so the renderer sees the next state (so the timeline's
// warnings for a frame's rows come one frame early). Stops at the first
// failure with *error naming the frame.
bool renderTimeline(FrameStepper& frames, const FrameRenderer& render, FrameSink& sink, ProgressBar* progress,
                    TimelineRenderStats* stats, std::string* error);

}  // namespace facsrig::session
