// Test support: how far apart the lips are on the mesh. The inner-lip
// vertices come from data next to the head, never from the test:
// assets/face/landmarks.json (68 Multi-PIE landmarks; inner lips 60-67,
// pairs 61/67, 62/66, 63/65) when the head has it, else assets/face/lips.json.
// The gap is the mean vertical (glTF +Y) distance of the pairs after CPU
// morph blending, in millimetres; negative when the lips press into each other.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "core/au_controller.hpp"
#include "model/model.hpp"
#include "render/morph_blender.hpp"
#include "render/pose_binding.hpp"
#include "core/rig_profile.hpp"

namespace facsrig::test {

struct LipPairs {
  std::size_t mesh = 0;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;  // upper, lower
};

std::variant<LipPairs, std::string> loadLipPairs(const std::string& faceDir, const model::Model& m);

class LipGauge {
 public:
  LipGauge(const model::Model& m, const core::RigProfile& profile, LipPairs lips);
  double gapMm(const core::FaceState& state);

 private:
  const model::Model& model_;
  const core::RigProfile& profile_;
  render::PoseBinding binding_;
  LipPairs lips_;
  render::MorphBlender blender_;
  core::RigPose rig_;
  render::ModelPose pose_;
};

}  // namespace facsrig::test
