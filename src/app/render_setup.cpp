#include "app/render_setup.hpp"

#include "runtime/assets.hpp"
#include "model/gltf_loader.hpp"
#include "runtime/run_options.hpp"

namespace facsrig::app {

std::string defaultModelPath() { return runtime::assetPath("face/face.glb"); }

std::variant<LoadedCharacter, std::string> loadCharacter(const std::string& modelPath, const std::string& profileSpec) {
  auto model = model::loadModel(modelPath.empty() ? defaultModelPath() : modelPath);
  if (auto* e = std::get_if<std::string>(&model)) return *e;
  auto profile = runtime::loadProfile(profileSpec);
  if (auto* e = std::get_if<std::string>(&profile)) return *e;
  return LoadedCharacter{std::move(std::get<model::Model>(model)), std::move(std::get<core::RigProfile>(profile))};
}

}  // namespace facsrig::app
