#include "plugins/vmc/vmc_receiver.hpp"

#include <algorithm>

#include "plugins/streams/head_pose.hpp"
#include "plugins/vmc/vrm_presets.hpp"

namespace facsrig::plugins::vmc {
namespace {

constexpr std::string_view kVal = "/VMC/Ext/Blend/Val";
constexpr std::string_view kApply = "/VMC/Ext/Blend/Apply";
constexpr std::string_view kBone = "/VMC/Ext/Bone/Pos";

bool shaped(const streams::OscMessage& m, std::string_view kinds) {
  if (m.args.size() != kinds.size()) return false;
  for (std::size_t k = 0; k < kinds.size(); ++k)
    if (kinds[k] == 's' ? !m.args[k].isText() : !m.args[k].isNumber()) return false;
  return true;
}

}  // namespace

std::string VmcReceiver::check(const std::vector<streams::OscMessage>& messages) {
  for (const streams::OscMessage& m : messages) {
    if (m.path == kVal && !shaped(m, "sf")) return m.path + ": expected s f (name, weight)";
    if (m.path == kBone && !shaped(m, "sfffffff")) return m.path + ": expected s f f f f f f f (name, position, quaternion)";
    if (m.path == kVal && m.args[0].text.size() > 64) return m.path + ": blend shape name longer than 64 bytes";
  }
  return {};
}

std::vector<core::TargetRequest> VmcReceiver::take(const std::vector<streams::OscMessage>& messages, core::SourceId source,
                                             const core::AuController& c) {
  std::vector<core::TargetRequest> out;
  for (const streams::OscMessage& m : messages) {
    if (m.path == kVal) {
      if (pending_ >= kMaxPendingNames) continue;  // a frame cannot grow without bound
      ++pending_;
      const std::string& name = m.args[0].text;
      const double w = std::clamp(m.args[1].number, 0.0, 1.0);
      if (auto t = arkit_.target(name)) weights_[*t] = w;
      else if (const auto* preset = vrmPreset(name))
        for (const core::AuValue& v : *preset) presets_.push_back({v.channel, v.value * w});
      else ++unknownNames_;
    } else if (m.path == kApply) {
      readyWeights_ = weights_;
      readyPresets_ = presets_;
      readySource_ = source;
      std::fill(weights_.begin(), weights_.end(), 0.0);
      presets_.clear();
      pending_ = 0;
      ++frames_;
    } else if (m.path == kBone && m.args[0].text == "Head") {
      const glm::quat q(float(m.args[7].number), float(m.args[4].number), float(m.args[5].number), float(m.args[6].number));
      if (glm::length(q) < 1e-6f) continue;  // not a rotation
      core::TargetRequest r;
      r.merge = true;
      r.speed = 1.0;
      r.source = source;
      for (const core::AuValue& v : streams::headAus(streams::headAngles(q)))
        if (c.supported(v.channel)) r.values.push_back(v);
      out.push_back(std::move(r));
    }
  }
  return out;
}

std::optional<core::TargetRequest> VmcReceiver::frame(const core::AuController& c) {
  if (!readySource_) return std::nullopt;
  // VRM presets add up (Joy with A); ARKit AUs and presets combine by max.
  std::vector<core::AuValue> extra;
  for (const core::AuValue& v : readyPresets_) {
    auto it = std::find_if(extra.begin(), extra.end(), [&](const core::AuValue& e) { return e.channel == v.channel; });
    if (it == extra.end()) extra.push_back(v);
    else it->value = std::min(5.0, it->value + v.value);
  }
  core::TargetRequest r = arkit_.request(readyWeights_, extra, *readySource_, c);
  readySource_.reset();
  return r;
}

}  // namespace facsrig::plugins::vmc
