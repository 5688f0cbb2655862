#include "plugins/streams/arkit_input.hpp"

#include <algorithm>

#include "runtime/assets.hpp"

namespace facsrig::plugins::streams {

bool ArkitInput::load(std::string* error) {
  auto p = core::RigProfile::load(runtime::assetPath("profiles/arkit.json"));
  if (auto* e = std::get_if<std::string>(&p)) {
    *error = *e;
    return false;
  }
  profile_ = std::make_unique<core::RigProfile>(std::get<core::RigProfile>(std::move(p)));
  retarget_ = std::make_unique<core::ArkitRetarget>(*profile_);
  return true;
}

core::TargetRequest ArkitInput::request(const std::vector<double>& weights, const std::vector<core::AuValue>& extra,
                                  core::SourceId source, const core::AuController& c) const {
  retarget_->solve(weights, scratch_);
  std::vector<bool> touched(scratch_.size(), false);
  for (const core::AuValue& v : extra) {
    scratch_[v.channel] = std::max(scratch_[v.channel], std::clamp(v.value, 0.0, 5.0));
    touched[v.channel] = true;
  }
  core::TargetRequest r;
  r.merge = true;
  r.speed = 1.0;
  r.source = source;
  for (core::ChannelId ch = 0; ch < scratch_.size(); ++ch)
    if (c.supported(ch) && (retarget_->drives(ch) || touched[ch])) r.values.push_back({ch, scratch_[ch]});
  return r;
}

}  // namespace facsrig::plugins::streams
