// Connects a rig profile to a model: each profile target name to the morph
// targets that carry it (in every mesh), each profile node to a model node.
// Names match exactly, else by ARKit spelling: eyeBlinkLeft, eyeBlink_L and
// EyeBlinkLeft are one name, and a midline name with only _L/_R halves in
// the model drives both (docs/profile-format.md, "Target names").
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "model/model.hpp"
#include "core/rig_profile.hpp"

namespace facsrig::render {

// What the renderer draws for one frame: per mesh, per morph target weights;
// per node a rotation and translation on top of the rest pose.
struct ModelPose {
  std::vector<std::vector<float>> weights;  // [mesh][target]
  std::vector<glm::quat> rotation;          // [node], identity = rest
  std::vector<glm::vec3> translation;       // [node], zero = rest
};

ModelPose restPose(const model::Model& m);

// "eyeBlink_L" -> "eyeblinkleft": the spelling-independent key of a name.
std::string canonicalTargetName(std::string_view name);

class PoseBinding {
 public:
  PoseBinding(const model::Model& model, const core::RigProfile& profile);

  // Profile targets and nodes the model lacks, as the profile's own errors
  // ("arkit.json: /channels/AU12L/targets/mouthSmileLeft: morph target ... not in model x.glb").
  const std::vector<std::string>& problems() const { return problems_; }
  // Which profile targets / nodes were found.
  bool targetBound(std::size_t profileTarget) const { return !targets_[profileTarget].empty(); }
  bool nodeBound(std::size_t profileNode) const { return nodes_[profileNode] >= 0; }
  // The model's name for a profile target (first match), empty when unbound.
  std::string modelTargetName(std::size_t profileTarget) const;

  void apply(const core::RigPose& pose, ModelPose& out) const;

 private:
  struct Slot {
    std::size_t mesh, target;
  };
  const model::Model& model_;
  std::vector<std::vector<Slot>> targets_;  // per profile target
  std::vector<int> nodes_;                  // per profile node
  std::vector<std::string> problems_;
};

}  // namespace facsrig::render
