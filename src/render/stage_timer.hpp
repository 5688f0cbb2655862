// Per-stage frame timing for `facsrig bench --stages`. Off by default: then
// every hook is a branch and nothing else. On, each mark() waits for the GPU
// (glFinish) so the time since the previous mark belongs to that stage alone;
// this serialises llvmpipe's pipeline, so totals run above the unprofiled
// frame time, but the pixels are the same.
#pragma once

#include <array>
#include <chrono>
#include <string_view>

#include "render/gl_api.hpp"

namespace facsrig::render {

enum class Stage {
  Blend,      // CPU morph blending
  Upload,     // vertex buffer uploads
  Cull,       // triangles dropped on the CPU, their index uploads
  Setup,      // clears, uniforms, sorting
  Skin,       // skin, lips, brows
  Eyes,       // eyeballs
  Mouth,      // teeth, tongue, mouth cavity
  Other,      // opaque parts of no known kind
  Layers,     // lashes, hair, masked and blended layers (cornea)
  Backdrop,   // the neutral background
  Antialias,  // FXAA pass or MSAA resolve
  Readback,   // glReadPixels and row flip
  Encode,     // PNG encoding (bench only)
  Count
};
std::string_view stageName(Stage s);

// Milliseconds since `t` (the renderer's FrameStats figures).
inline double msSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

class StageTimer {
 public:
  explicit StageTimer(const GlApi* gl = nullptr) : gl_(gl) {}
  bool enabled() const { return gl_ != nullptr; }

  // Starts a frame's clock (waits for earlier GL work first).
  void start();
  // Ends the stage that ran since the last mark: waits for GL, adds the time.
  void mark(Stage s);
  // Adds CPU-only time measured elsewhere (no GL wait).
  void add(Stage s, double ms) {
    if (gl_) totals_[std::size_t(s)] += ms;
  }
  void endFrame() { ++frames_; }

  void reset();
  int frames() const { return frames_; }
  // Mean milliseconds per frame in stage s.
  double meanMs(Stage s) const { return frames_ ? totals_[std::size_t(s)] / frames_ : 0.0; }

 private:
  const GlApi* gl_;
  std::chrono::steady_clock::time_point last_{};
  std::array<double, std::size_t(Stage::Count)> totals_{};
  int frames_ = 0;
};

}  // namespace facsrig::render
