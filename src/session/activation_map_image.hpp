// Drawing activation maps (heat maps) as labelled images: AU names down the
// left, time in seconds along the bottom, a 0-5 colour scale; brighter =
// stronger (black - red - yellow - white). Two maps are drawn side by side.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "session/activation_map.hpp"
#include "image/image.hpp"

namespace facsrig::session {

struct HeatmapPanel {
  const ActivationMap* map;
  std::string title;  // e.g. the input file's name
};

// The colour of an intensity 0-5 (monotonic in brightness).
image::Rgba8 heatColor(double intensity);

// One panel per map, side by side; `caption` (e.g. "r = 0.87") under the panels.
image::Image drawHeatmaps(const std::vector<HeatmapPanel>& panels, const std::string& caption);

}  // namespace facsrig::session
