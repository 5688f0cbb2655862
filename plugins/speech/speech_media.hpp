// The media side of offline speech: the frame sinks (PNG directory and a
// silent video) and muxing the voice into the video with ffmpeg.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "session/frame_sink.hpp"

namespace facsrig::render {
class OffscreenRenderer;
}

namespace facsrig::plugins::speech {

// Writes one frame to every sink; false with *error at the first failure.
bool writeFrameToAll(std::vector<std::unique_ptr<session::FrameSink>>& sinks, const image::Image& img, std::string* error);
// H.264 from `silentVideo` and the WAV as AAC into `out` (ffmpeg).
bool muxVoice(const std::string& silentVideo, const std::string& wav, const std::string& out, std::string* error);
// The PNG directory (when outDir is given) and/or the silent video (when given).
bool makeSpeechSinks(const std::string& outDir, const std::string& silentVideo, std::uint64_t frames, double fps,
                     const render::OffscreenRenderer& renderer, std::vector<std::unique_ptr<session::FrameSink>>& sinks,
                     std::string* error, bool overwrite = false);

}  // namespace facsrig::plugins::speech
