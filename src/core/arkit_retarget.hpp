// ARKit blend shape weights -> AU intensities, by inverting a rig profile
// (assets/profiles/arkit.json) per frame, so every face stream (VMC, Live Link
// Face, iFacialMocap) enters the rig as AUs.
//
// The profile is linear per channel: weight_t = sum_c a_tc * f_c(i_c). The
// solve is a bounded least squares in factor space (0 <= f_c <= f_c(5)),
// min |A f - y|^2, by non-negative orthogonal matching pursuit: the unknown
// whose shapes best match the unexplained rest joins, the bounded problem is
// re-solved on the joined ones by projected coordinate descent, until the
// rest is explained. So the one AU that explains a pattern wins over a sum
// of others (AU23 over AU24 + AU28, AU45 over AU43L + AU43R). Channels whose column is a multiple of another's cannot be told
// apart from ARKit weights: they are left out (aliases(); AU46L -> AU43L),
// and the left and right halves of an AU that drive the same shapes (AU1 ->
// browInnerUp) are one unknown applied to both.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/au_controller.hpp"
#include "core/rig_profile.hpp"

namespace facsrig::core {

class ArkitRetarget {
 public:
  struct Alias {
    ChannelId channel;  // not solved for
    ChannelId as;       // its pattern comes back as this channel
  };

  explicit ArkitRetarget(const RigProfile& profile);

  // The profile's target index for a shape name in any ARKit spelling
  // (eyeBlinkLeft, eyeBlink_L, EyeBlinkLeft); nothing if the profile has none.
  std::optional<std::size_t> target(std::string_view name) const;
  std::size_t targetCount() const { return targetNames_.size(); }
  const std::vector<std::string>& targetNames() const { return targetNames_; }

  // Weights per profile target (0-1; others are clamped) -> intensity per
  // channel (every channel; 0 for channels the profile does not drive).
  // Bounded work: at most kMaxSweeps passes over the unknowns.
  std::vector<double> solve(const std::vector<double>& weights) const;
  void solve(const std::vector<double>& weights, std::vector<double>& intensities) const;

  const std::vector<Alias>& aliases() const { return aliases_; }
  // Channels the profile drives shapes with (solved or aliased): a stream
  // of ARKit weights owns these.
  bool drives(ChannelId c) const { return c < driven_.size() && driven_[c]; }
  // True for one half of an AU whose halves drive the same shapes (AU1L):
  // solved as one unknown, so AU1L alone comes back as AU1 at half.
  bool tied(ChannelId c) const { return c < tied_.size() && tied_[c]; }
  std::size_t unknowns() const { return unknowns_.size(); }

  // Bounded work per frame: at most kMaxSupport unknowns join, each
  // re-solve at most kMaxSweeps passes.
  static constexpr std::size_t kMaxSupport = 24;
  static constexpr int kMaxSweeps = 200;
  static constexpr double kMinCorrelation = 1e-7;  // weights this small are noise
  static constexpr double kResidual = 1e-10;        // explained: stop

 private:
  struct Unknown {
    std::vector<ChannelId> channels;                 // one, or the L and R halves
    std::vector<std::pair<std::size_t, double>> column;  // target, coefficient
    double upper = 1.0;                              // f(5)
    double norm = 1.0;
  };
  void coordinateDescent(std::vector<double>& f, std::vector<double>& grad,
                         const std::vector<std::size_t>& support) const;
  double intensityFor(std::size_t unknown, double factor) const;

  const RigProfile& profile_;
  std::vector<std::string> targetNames_;
  std::vector<std::string> canonical_;  // spelling-independent target names
  std::vector<Unknown> unknowns_;
  std::vector<std::vector<double>> curveTables_;  // per unknown: factor at i = 5k/100
  std::vector<double> gram_;            // unknowns x unknowns, row-major
  std::vector<Alias> aliases_;
  std::vector<bool> driven_, tied_;
};

// "eyeBlink_L" -> "eyeblinkleft": the spelling-independent key of an ARKit name.
std::string arkitKey(std::string_view name);

}  // namespace facsrig::core
