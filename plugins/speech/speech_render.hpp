// `facsrig render --say "TEXT" --fps F --out DIR [--video out.mp4]`: the head
// speaking, offline at exactly the speech's timing. Frame k shows time k/fps
// of the voice; the frames, the voice as DIR/speech.wav, and with --video
// both muxed by ffmpeg (H.264 + AAC), audio padded to the video's length.
// --aus gives the expression spoken with (a smile stays a smile).
#pragma once

#include <string>
#include <vector>

#include "core/au_controller.hpp"
#include "runtime/cli_fwd.hpp"

namespace facsrig::render {
class OffscreenRenderer;
}

namespace facsrig::plugins::speech {

struct SpeechRenderOptions {
  std::string say;
  std::string voice = "en-us";
  int rate = 160;
  std::string table;  // default: assets/speech/visemes.json
  double tail = 0.5;  // seconds after the voice, so the mouth is seen returning

  void add(CLI::App& sub);
  bool active() const { return !say.empty(); }
};

// Returns the exit status, having printed any error.
int renderSpeechJob(const SpeechRenderOptions& s, const std::vector<core::AuValue>& expression, const core::ControllerConfig& config,
                    bool idle, double fps, const std::string& outDir, const std::string& video,
                    render::OffscreenRenderer& renderer);

}  // namespace facsrig::plugins::speech
