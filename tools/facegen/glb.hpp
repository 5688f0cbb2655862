// A small deterministic glTF 2.0 binary (GLB) builder.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

namespace facegen {

class GlbBuilder {
 public:
  GlbBuilder();
  nlohmann::json& doc() { return j_; }
  // Raw bytes into the binary chunk; returns the bufferView index.
  int addView(const void* data, std::size_t bytes, int target = 0, int stride = 0);
  int addVec3(const std::vector<glm::vec3>& v, bool minmax);
  int addVec2(const std::vector<glm::vec2>& v);
  int addVec4(const std::vector<glm::vec4>& v);
  int addIndices(const std::vector<unsigned>& idx);
  // Sparse VEC3 accessor of `count` elements; only (index, value) pairs stored.
  int addSparseVec3(std::size_t count, const std::vector<unsigned>& idx,
                    const std::vector<glm::vec3>& val, bool minmax);
  // The same, with the indices already in bufferView `indexView` (uint32),
  // so POSITION and NORMAL deltas of one target share them.
  int addSparseVec3(std::size_t count, int indexView, std::size_t n, const std::vector<glm::vec3>& val, bool minmax);
  // Sparse SCALAR float accessor of `count` elements (zero but at `idx`).
  int addSparseScalar(std::size_t count, const std::vector<unsigned>& idx, const std::vector<float>& val);
  int addPng(const std::vector<unsigned char>& png);  // returns image index
  std::vector<unsigned char> finish() const;

 private:
  nlohmann::json j_;
  std::vector<unsigned char> bin_;
};

// The two chunks of a GLB file, for tests and checks.
bool splitGlb(const std::vector<unsigned char>& file, std::string& json, std::vector<unsigned char>& bin);

}  // namespace facegen
