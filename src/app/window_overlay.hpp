// The live window's overlay (H): active AUs as bars, the runtime's status
// lines (input bank, mode, ...), idle switches and the frame rate, drawn on
// the CPU with the built-in bitmap font.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/au_controller.hpp"
#include "image/image.hpp"

namespace facsrig::app {

struct OverlayInfo {
  double fps = 0.0;
  float renderScale = 1.0f;  // shown when below 1 (--render-scale)
  std::vector<std::pair<std::string, std::string>> status;
};

// An RGBA image (transparent where nothing is drawn) sized to its content;
// `scale` enlarges the font for big windows.
image::Image drawOverlay(const core::FaceState& state, const OverlayInfo& info, int scale);

}  // namespace facsrig::app
