#include "bundled_head.hpp"

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "model/gltf_loader.hpp"

namespace facsrig::test {

std::string assetsDir() {
  const char* env = std::getenv("FACSRIG_ASSETS");
  return env && *env ? env : FACSRIG_SOURCE_ASSETS;
}

std::string bundledHeadPath() { return assetsDir() + "/face/face.glb"; }

const model::Model* bundledHead() {
  static const std::unique_ptr<const model::Model> head = []() -> std::unique_ptr<const model::Model> {
    if (!std::filesystem::exists(bundledHeadPath())) return nullptr;
    auto loaded = model::loadModel(bundledHeadPath());
    if (auto* e = std::get_if<std::string>(&loaded)) throw std::runtime_error(*e);
    return std::make_unique<const model::Model>(std::get<model::Model>(std::move(loaded)));
  }();
  return head.get();
}

}  // namespace facsrig::test
