#include "identity_file.hpp"

#include <algorithm>
#include <cstring>
#include <string>

#include "ict.hpp"

namespace facegen {

namespace {

void put32(std::vector<std::uint8_t>& b, std::uint32_t x) {
  for (int i = 0; i < 4; ++i) b.push_back(std::uint8_t((x >> (8 * i)) & 0xff));
}

}  // namespace

std::vector<std::uint8_t> identityFile(std::size_t objVertices, const std::vector<std::uint32_t>& topo,
                                       const std::vector<std::vector<glm::vec3>>& modes, IdentityReport& report) {
  std::vector<std::uint8_t> id;
  for (char c : std::string("FRIDENT1")) id.push_back(std::uint8_t(c));
  put32(id, std::uint32_t(objVertices));
  put32(id, std::uint32_t(kIdentityModes));
  put32(id, std::uint32_t(topo.size()));
  put32(id, 0);
  for (std::uint32_t t : topo) put32(id, t);
  for (const auto& mode : modes) {
    const QuantisedMode q = quantiseMode(mode, kIdentityMaxError);
    report.worstError = std::max(report.worstError, q.maxError);
    report.wideModes += q.bytes == 2;
    put32(id, std::uint32_t(q.bytes));
    std::uint32_t sb;
    std::memcpy(&sb, &q.scale, 4);
    put32(id, sb);
    for (std::int16_t v : q.q) {
      id.push_back(std::uint8_t(std::uint16_t(v) & 0xff));
      if (q.bytes == 2) id.push_back(std::uint8_t(std::uint16_t(v) >> 8));
    }
    while (id.size() % 4) id.push_back(0);
  }
  return id;
}

}  // namespace facegen
