#include "render/pose_binding.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "core/arkit_retarget.hpp"

namespace facsrig::render {

ModelPose restPose(const model::Model& m) {
  ModelPose p;
  for (const auto& mesh : m.meshes) p.weights.push_back(mesh.defaultWeights);
  p.rotation.assign(m.nodes.size(), glm::quat(1, 0, 0, 0));
  p.translation.assign(m.nodes.size(), glm::vec3(0.0f));
  return p;
}

// The ARKit spelling rule core uses to read streams (eyeBlink_L = eyeBlinkLeft).
std::string canonicalTargetName(std::string_view name) { return core::arkitKey(name); }

PoseBinding::PoseBinding(const model::Model& model, const core::RigProfile& profile) : model_(model) {
  std::map<std::string, std::vector<Slot>> exact, canonical;
  for (std::size_t m = 0; m < model.meshes.size(); ++m)
    for (std::size_t t = 0; t < model.meshes[m].targetNames.size(); ++t) {
      exact[model.meshes[m].targetNames[t]].push_back({m, t});
      canonical[canonicalTargetName(model.meshes[m].targetNames[t])].push_back({m, t});
    }
  std::set<std::string> found;
  for (const std::string& name : profile.targetNames()) {
    std::vector<Slot> slots;
    const std::string key = canonicalTargetName(name);
    if (auto it = exact.find(name); it != exact.end()) slots = it->second;
    else if (auto jt = canonical.find(key); jt != canonical.end()) slots = jt->second;
    else {
      // A midline shape some tools split in two (ICT's browInnerUp_L/_R, cheekPuff_L/_R).
      auto l = canonical.find(key + "left"), r = canonical.find(key + "right");
      if (l != canonical.end() && r != canonical.end()) {
        slots = l->second;
        slots.insert(slots.end(), r->second.begin(), r->second.end());
      }
    }
    if (!slots.empty()) found.insert(name);
    targets_.push_back(std::move(slots));
  }
  std::set<std::string> foundNodes;
  for (const std::string& name : profile.nodeNames()) {
    const int n = model.findNode(name);
    if (n >= 0) foundNodes.insert(name);
    nodes_.push_back(n);
  }
  // The core words the errors, with the profile's JSON paths.
  const std::string modelName = model.source.substr(model.source.find_last_of('/') + 1);
  problems_ = profile.checkModel(found, foundNodes, modelName);
}

std::string PoseBinding::modelTargetName(std::size_t profileTarget) const {
  if (targets_[profileTarget].empty()) return {};
  const Slot& s = targets_[profileTarget].front();
  return model_.meshes[s.mesh].targetNames[s.target];
}

void PoseBinding::apply(const core::RigPose& pose, ModelPose& out) const {
  if (out.weights.size() != model_.meshes.size()) out = restPose(model_);
  for (std::size_t m = 0; m < model_.meshes.size(); ++m) out.weights[m] = model_.meshes[m].defaultWeights;
  for (std::size_t t = 0; t < targets_.size() && t < pose.weights.size(); ++t)
    for (const Slot& s : targets_[t]) out.weights[s.mesh][s.target] += pose.weights[t];
  std::fill(out.rotation.begin(), out.rotation.end(), glm::quat(1, 0, 0, 0));
  std::fill(out.translation.begin(), out.translation.end(), glm::vec3(0.0f));
  for (std::size_t n = 0; n < nodes_.size() && n < pose.nodes.size(); ++n) {
    if (nodes_[n] < 0) continue;
    out.rotation[std::size_t(nodes_[n])] = pose.nodes[n].rotation;
    out.translation[std::size_t(nodes_[n])] = pose.nodes[n].translation;
  }
}

}  // namespace facsrig::render
