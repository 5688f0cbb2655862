// identity.bin: ICT's identity modes quantised per mode, with the render
// vertex -> OBJ vertex map (format: docs/face.md, "identity.bin").
#pragma once
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace facegen {

constexpr float kIdentityMaxError = 5e-5f;  // m: 0.05 mm

struct IdentityReport {
  int wideModes = 0;      // stored as int16
  float worstError = 0.0f;  // m
};
std::vector<std::uint8_t> identityFile(std::size_t objVertices, const std::vector<std::uint32_t>& topo,
                                       const std::vector<std::vector<glm::vec3>>& modes, IdentityReport& report);

}  // namespace facegen
