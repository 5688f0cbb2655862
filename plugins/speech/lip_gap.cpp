#include "plugins/speech/lip_gap.hpp"

#include <filesystem>
#include <map>
#include <fstream>
#include <nlohmann/json.hpp>

#include "model/identity.hpp"

namespace facsrig::test {
namespace {

std::optional<nlohmann::json> readJson(const std::string& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  auto j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded()) return std::nullopt;
  return j;
}

// The 68 vertex indices of a landmarks file, whichever key holds them.
std::optional<std::vector<std::uint32_t>> landmarkIndices(const nlohmann::json& j) {
  auto asList = [](const nlohmann::json& a) -> std::optional<std::vector<std::uint32_t>> {
    if (!a.is_array() || a.size() != 68) return std::nullopt;
    std::vector<std::uint32_t> v;
    for (const auto& x : a) {
      if (x.is_number_unsigned()) v.push_back(x.get<std::uint32_t>());
      else if (x.is_object() && x.contains("vertex") && x["vertex"].is_number_unsigned()) v.push_back(x["vertex"].get<std::uint32_t>());
      else return std::nullopt;
    }
    return v;
  };
  if (auto v = asList(j)) return v;
  for (const char* key : {"landmarks", "vertices", "indices", "vertex"})
    if (j.is_object() && j.contains(key))
      if (auto v = asList(j[key])) return v;
  return std::nullopt;
}

std::size_t meshNamed(const model::Model& m, const nlohmann::json& j) {
  const std::string name = j.is_object() ? j.value("mesh", "") : "";
  for (std::size_t i = 0; i < m.meshes.size(); ++i)
    if (name.empty() ? !m.meshes[i].targetNames.empty() : m.meshes[i].name == name) return i;
  return 0;
}

}  // namespace

std::variant<LipPairs, std::string> loadLipPairs(const std::string& faceDir, const model::Model& m) {
  LipPairs lips;
  const std::string landmarks = faceDir + "/landmarks.json", pairsFile = faceDir + "/lips.json";
  if (auto j = readJson(landmarks)) {
    auto idx = landmarkIndices(*j);
    if (!idx) return landmarks + ": no list of 68 landmark vertex indices found";
    lips.mesh = meshNamed(m, *j);
    // Indices in ICT's own topology ("ict") are mapped to render vertices
    // (split at uv seams) through identity.bin's table.
    if (j->value("topology", "") == "ict") {
      auto modes = model::loadIdentityModes(faceDir + "/identity.bin");
      if (auto* e = std::get_if<std::string>(&modes)) return *e;
      std::map<std::uint32_t, std::uint32_t> first;
      const auto& topo = std::get<model::IdentityModes>(modes).topo;
      for (std::uint32_t i = 0; i < topo.size(); ++i) first.try_emplace(topo[i], i);
      for (auto& v : *idx) {
        const auto it = first.find(v);
        if (it == first.end()) return landmarks + ": ICT vertex " + std::to_string(v) + " not in the model";
        v = it->second;
      }
    }
    lips.pairs = {{(*idx)[61], (*idx)[67]}, {(*idx)[62], (*idx)[66]}, {(*idx)[63], (*idx)[65]}};
  } else if (auto p = readJson(pairsFile)) {
    lips.mesh = meshNamed(m, *p);
    for (const auto& pair : (*p)["pairs"]) lips.pairs.emplace_back(pair[0].get<std::uint32_t>(), pair[1].get<std::uint32_t>());
  } else {
    return faceDir + ": neither landmarks.json nor lips.json";
  }
  if (lips.mesh >= m.meshes.size() || m.meshes[lips.mesh].streams.empty()) return faceDir + ": lip mesh not in the model";
  for (auto [u, l] : lips.pairs)
    if (std::max(u, l) >= m.meshes[lips.mesh].streams[0].positions.size()) return faceDir + ": lip vertex out of range";
  return lips;
}

LipGauge::LipGauge(const model::Model& m, const core::RigProfile& profile, LipPairs lips)
    : model_(m), profile_(profile), binding_(m, profile), lips_(std::move(lips)), blender_(m.meshes[lips_.mesh].streams[0]) {}

double LipGauge::gapMm(const core::FaceState& state) {
  profile_.evaluate(state, rig_);
  pose_ = render::restPose(model_);
  binding_.apply(rig_, pose_);
  blender_.blend(pose_.weights[lips_.mesh]);
  const auto& p = blender_.positions();
  double sum = 0.0;
  for (auto [u, l] : lips_.pairs) sum += p[u].y - p[l].y;
  return 1000.0 * sum / double(lips_.pairs.size());
}

}  // namespace facsrig::test
