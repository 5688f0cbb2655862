// Where offline-rendered frames go: a directory of numbered PNGs, or an
// ffmpeg process reading raw RGBA frames on its stdin (for --video).
#pragma once

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

#include "image/image.hpp"

namespace facsrig::session {

class FrameSink {
 public:
  virtual ~FrameSink() = default;
  // Frames arrive in order, all the same size; false with *error on failure.
  virtual bool write(const image::Image& frame, std::string* error) = 0;
  // Completes the output (closes the video); false with *error on failure.
  virtual bool finish(std::string* error) = 0;
  virtual std::string describe() const = 0;
};

// DIR/frame_000000.png, frame_000001.png, ... (at least 6 digits, more when
// `frameCount` needs them). Creates DIR; refuses to overwrite existing frames
// unless `overwrite`.
std::unique_ptr<FrameSink> makePngDirectorySink(const std::string& dir, std::uint64_t frameCount, std::string* error,
                                                bool overwrite = false);
// The PNG file name of frame k in such a directory.
std::string pngFrameName(std::uint64_t frame, std::uint64_t frameCount);

// Whether an `ffmpeg` executable is on PATH.
bool ffmpegAvailable();
// ffmpeg -f rawvideo -pix_fmt rgba -s WxH -r FPS -i - ... out; H.264 (yuv420p) for .mp4.
std::unique_ptr<FrameSink> makeFfmpegSink(const std::string& outPath, int width, int height, double fps,
                                          std::string* error);

}  // namespace facsrig::session
