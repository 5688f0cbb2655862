// What every ARKit-speaking stream (VMC, Live Link Face) shares: the bundled
// ARKit profile (assets/profiles/arkit.json) and its inverse, turning one
// frame of blend shape weights into one AU TargetRequest, so the controller,
// dynamics, recording and every output see AUs.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/arkit_retarget.hpp"

namespace facsrig::plugins::streams {

class ArkitInput {
 public:
  // Loads the profile; false with a message naming the file.
  bool load(std::string* error);
  const core::RigProfile& profile() const { return *profile_; }
  const core::ArkitRetarget& retarget() const { return *retarget_; }
  std::optional<std::size_t> target(std::string_view name) const { return retarget_->target(name); }
  std::size_t targetCount() const { return retarget_->targetCount(); }

  // One frame: AUs solved from `weights` (per profile target), raised to any
  // `extra` levels (VRM presets, head AUs), as `source`, following at once
  // (speed 1). Channels the face cannot show are left out.
  core::TargetRequest request(const std::vector<double>& weights, const std::vector<core::AuValue>& extra, core::SourceId source,
                        const core::AuController& c) const;

 private:
  std::unique_ptr<core::RigProfile> profile_;
  std::unique_ptr<core::ArkitRetarget> retarget_;
  mutable std::vector<double> scratch_;
};

}  // namespace facsrig::plugins::streams
