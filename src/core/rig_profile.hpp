// The rig profile: how AU channels and idle channels become morph-target
// weights and node transforms for one face model. Format:
// docs/profile-format.md.
#pragma once

#include <array>
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <variant>
#include <vector>

#include "core/au_catalog.hpp"
#include "core/au_controller.hpp"
#include "core/idle_motion.hpp"

namespace facsrig::core {

// Piecewise-linear intensity curve: intensity 0-5 -> factor.
struct IntensityCurve {
  std::vector<std::pair<double, double>> points;  // empty = linear i / 5
  double operator()(double intensity) const;
};

struct NodeRotation {
  std::string node;
  glm::vec3 axis{0, 1, 0};
  double degrees = 0.0;
};

struct NodeTranslation {
  std::string node;
  glm::vec3 offset{0, 0, 0};
};

// What one channel drives.
struct ChannelMapping {
  std::vector<std::pair<std::size_t, double>> targets;   // target index, weight
  std::vector<std::pair<std::size_t, double>> negative;  // idle only: when v < 0
  std::vector<NodeRotation> rotate;
  std::vector<NodeTranslation> translate;
  std::optional<IntensityCurve> curve;
  double center = 0.0;  // idle only
  bool hasNegative = false;
};

// A node's transform relative to its rest pose.
struct NodePose {
  std::string node;
  glm::quat rotation{1, 0, 0, 0};
  glm::vec3 translation{0, 0, 0};
};

struct RigPose {
  std::vector<float> weights;    // per profile target (RigProfile::targetNames order)
  std::vector<NodePose> nodes;   // per profile node (RigProfile::nodeNames order)
};

class RigProfile {
 public:
  // Parses a profile; `source` names it in errors ("assets/face/profile.json").
  // On error returns "source: /json/path: reason".
  static std::variant<RigProfile, std::string> parse(std::string_view text, const std::string& source);
  static std::variant<RigProfile, std::string> load(const std::string& path);

  // A profile that supports every channel and drives nothing: lets the
  // engine run before any face is loaded.
  static RigProfile permissive();

  // Errors for targets or nodes the model lacks ("source: /channels/AU12L/targets/X: ...").
  std::vector<std::string> checkModel(const std::set<std::string>& modelTargets,
                                      const std::set<std::string>& modelNodes,
                                      const std::string& modelName) const;

  const std::string& name() const { return name_; }
  const std::string& source() const { return source_; }
  const std::vector<std::string>& targetNames() const { return targets_; }
  const std::vector<std::string>& nodeNames() const { return nodes_; }
  std::vector<bool> supportedChannels() const;
  bool supports(ChannelId c) const { return permissive_ || channels_[c].has_value(); }
  const std::optional<ChannelMapping>& mapping(ChannelId c) const { return channels_[c]; }
  const std::optional<ChannelMapping>& idleMapping(IdleChannel c) const { return idle_[std::size_t(c)]; }

  RigPose evaluate(const FaceState& state) const;
  void evaluate(const FaceState& state, RigPose& out) const;

 private:
  RigProfile() = default;
  std::string name_, source_;
  bool permissive_ = false;
  IntensityCurve curve_;
  std::vector<std::string> targets_;
  std::vector<std::pair<double, double>> ranges_;  // per target
  std::vector<std::string> nodes_;
  std::vector<std::optional<ChannelMapping>> channels_;
  std::array<std::optional<ChannelMapping>, kIdleChannelCount> idle_;
  // Where each mapping came from, for error messages: target index -> first JSON path.
  std::vector<std::string> targetPath_;
  std::vector<std::string> nodePath_;
  friend class ProfileParser;
};

}  // namespace facsrig::core
