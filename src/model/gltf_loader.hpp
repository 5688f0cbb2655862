// Loads a glTF 2.0 file (.glb or .gltf) into a Model, checking every index,
// size and count so bad input gives an error naming the file and the place
// ("face.glb: /accessors/4: reads past the end of bufferView 2") - never a crash.
#pragma once

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "model/model.hpp"

namespace facsrig::model {

struct LoadLimits {
  std::size_t maxVertices = 4u << 20;   // per accessor
  std::size_t maxIndices = 24u << 20;   // per primitive
  std::size_t maxTargets = 1024;        // per mesh
  std::size_t maxNodes = 1u << 16;
  std::size_t maxMeshes = 4096;
  int maxTextureSize = 8192;            // pixels per side
  // The file, and again its external buffers and images together (the bundled
  // head is 8.5 MB; a 2 GB sparse file is refused, not read).
  std::size_t maxFileBytes = std::size_t(512) << 20;
  std::uint64_t maxDecodedBytes = std::uint64_t(1) << 30;  // every accessor element decoded, from declared counts
  int maxJsonDepth = 64;                 // nesting of the JSON (tinygltf recurses)
};

std::variant<Model, std::string> loadModel(const std::string& path, const LoadLimits& limits = {});
// `name` is used in messages and to tell .glb from .gltf (by the bytes, not the name).
std::variant<Model, std::string> loadModelFromMemory(const std::vector<std::uint8_t>& bytes, const std::string& name,
                                                     const std::string& baseDir, const LoadLimits& limits = {});

}  // namespace facsrig::model
