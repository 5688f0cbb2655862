#include "render/stage_timer.hpp"

namespace facsrig::render {

std::string_view stageName(Stage s) {
  switch (s) {
    case Stage::Blend: return "blend";
    case Stage::Upload: return "upload";
    case Stage::Cull: return "cull";
    case Stage::Setup: return "setup";
    case Stage::Skin: return "skin";
    case Stage::Eyes: return "eyes";
    case Stage::Mouth: return "mouth";
    case Stage::Other: return "other opaque";
    case Stage::Layers: return "lashes+blended";
    case Stage::Backdrop: return "backdrop";
    case Stage::Antialias: return "antialias";
    case Stage::Readback: return "readback";
    case Stage::Encode: return "png encode";
    case Stage::Count: break;
  }
  return "?";
}

void StageTimer::start() {
  if (!gl_) return;
  gl_->Finish();
  last_ = std::chrono::steady_clock::now();
}

void StageTimer::mark(Stage s) {
  if (!gl_) return;
  gl_->Finish();
  const auto now = std::chrono::steady_clock::now();
  totals_[std::size_t(s)] += std::chrono::duration<double, std::milli>(now - last_).count();
  last_ = now;
}

void StageTimer::reset() {
  totals_.fill(0.0);
  frames_ = 0;
}

}  // namespace facsrig::render
