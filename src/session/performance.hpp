// A performance to play, render or map: a timeline (CSV or JSON) or an
// OpenFace 2.x CSV. One loader for `play`, `render --timeline/--openface` and
// `heatmap`, so the three read files the same way and say the same things.
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "session/openface.hpp"
#include "session/timeline.hpp"

namespace facsrig::session {

enum class PerformanceKind {
  Detect,    // by content: an OpenFace header, else a timeline
  Timeline,  // CSV or JSON timeline (an OpenFace file gets a hint)
  OpenFace,
};

struct Performance {
  Timeline timeline;
  bool openface = false;
  OpenFaceStats stats;                // for OpenFace input
  std::vector<std::string> warnings;  // problems that did not stop reading
};

// `command` ("facsrig play") names the way to read an OpenFace file given as
// a timeline, in the hint that follows the error.
std::variant<Performance, std::string> loadPerformance(const std::string& path, PerformanceKind kind,
                                                       const OpenFaceOptions& openface = {},
                                                       const std::string& command = "facsrig");

// One line about an OpenFace input: frames read, used, failed, below the
// confidence threshold, other faces.
std::string describeOpenFace(const Performance& p, double minConfidence);

}  // namespace facsrig::session
