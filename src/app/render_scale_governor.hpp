// The live window's dynamic resolution (--render-scale auto): picks the
// share of pixels the face is drawn at so that frames keep to a frame rate.
// On llvmpipe a frame's cost follows the pixels it shades, so the scale is
// what can give; stills, sequences and the bench never use it.
#pragma once

#include <array>
#include <cstddef>

namespace facsrig::app {

class RenderScaleGovernor {
 public:
  static constexpr float kStep = 0.05f;     // scales move on this grid: each size is a new set of targets
  static constexpr int kWindow = 20;        // frames per decision, judged by their median
  static constexpr int kHoldDecisions = 15; // after a step down, the level left stays out of reach this long,
  static constexpr int kMaxHoldDecisions = 240;  // doubled up to this when a step back up runs over again

  explicit RenderScaleGovernor(double targetFps = 60.0, float minScale = 0.5f, float maxScale = 1.0f);

  // `targetFps` is what the frames should keep to: 60, or a slower display's refresh rate.
  // One frame: `periodSeconds` from the last frame's start to this one's
  // (what the viewer sees, swap and any vsync wait included) and
  // `workSeconds` from its start until drawing finished, before the swap
  // (what a larger scale would cost more of). Returns the scale for the next frame.
  float frame(double periodSeconds, double workSeconds);
  float scale() const { return float(level_) * kStep; }

 private:
  void decide(double period, double work);

  double budget_;             // seconds per frame
  int min_, max_, level_;     // scales in steps of kStep
  std::array<double, kWindow> periods_{}, works_{};
  int count_ = 0;
  int ceiling_ = 1 << 20;     // the level that last ran over budget (none yet)
  int hold_ = 0;              // decisions left before the ceiling is lifted
  int holdLength_ = kHoldDecisions;
  bool lastStepUp_ = false;   // the last change was a step up (a probe)
  int sinceChange_ = 0;       // decisions since the last change
};

}  // namespace facsrig::app
