// `facsrig render --timeline FILE | --openface FILE.csv [--video out.mp4]`:
// offline rendering of a timeline at exactly its timing. The stepping, frame
// sinks and progress bar are in src/session; this file only wires them to
// the OSMesa renderer.
#pragma once

#include <string>

#include "core/au_controller.hpp"
#include "runtime/cli_fwd.hpp"

namespace facsrig::render {
class OffscreenRenderer;
}

namespace facsrig::app {

struct TimelineRenderOptions {
  std::string timeline;
  std::string openface;
  double confidence = 0.8;
  std::string video;
  bool overwrite = false;  // --overwrite: replace an existing video or frames
  int maxFrames = 0;       // render's --frames: at most this many (0: the whole timeline)

  void add(CLI::App& sub);
  bool active() const { return !timeline.empty() || !openface.empty(); }
};

// Renders the timeline's frames at `fps` to numbered PNGs in `outDir` (and/or
// a video through ffmpeg); returns the exit status, having printed any error.
int renderTimelineJob(const TimelineRenderOptions& t, const core::ControllerConfig& config, bool idle, double fps,
                      const std::string& outDir, render::OffscreenRenderer& renderer);

}  // namespace facsrig::app
