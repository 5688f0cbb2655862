#include "input/hid_field.hpp"

#include <algorithm>

namespace facsrig::input {

std::optional<std::int64_t> extractRaw(const HidField& f, std::span<const std::uint8_t> report) {
  if (f.bits < 1 || f.bits > 32 || f.firstBit() < 0 || std::size_t(f.endBit()) > report.size() * 8) return std::nullopt;
  std::uint64_t v = 0;
  for (int i = 0; i < f.bits; ++i) {
    const int b = f.firstBit() + i;
    if (report[std::size_t(b / 8)] & (1u << (b % 8))) v |= std::uint64_t(1) << i;
  }
  if (f.isSigned && (v & (std::uint64_t(1) << (f.bits - 1)))) return std::int64_t(v) - (std::int64_t(1) << f.bits);
  return std::int64_t(v);
}

double normaliseField(const HidField& f, std::int64_t raw) {
  const double span = f.logicalMax - f.logicalMin;
  double u = span == 0.0 ? 0.0 : (double(raw) - f.logicalMin) / span;
  u = std::clamp(u, 0.0, 1.0);
  return f.bipolar ? 2.0 * u - 1.0 : u;
}

}  // namespace facsrig::input
