// A field of a HID input report: where its bits are and what they mean.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace facsrig::input {

struct HidField {
  std::string name;
  int report = 0;     // report id; 0 = the device does not number its reports
  int byte = 0;       // offset in the bytes hid_read returns (byte 0 is the id for numbered reports)
  int bit = 0;        // 0 = least significant bit of that byte
  int bits = 8;       // 1-32, little-endian across bytes, as HID packs them
  bool isSigned = false;
  double logicalMin = 0.0, logicalMax = 255.0;
  bool bipolar = false;  // normalise to -1..1 (a centred axis) instead of 0..1

  int firstBit() const { return byte * 8 + bit; }
  int endBit() const { return firstBit() + bits; }
};

// The raw integer of a field, or nothing when the report is too short.
std::optional<std::int64_t> extractRaw(const HidField& f, std::span<const std::uint8_t> report);
// The field normalised over its logical range: 0..1, or -1..1 when bipolar; clamped.
double normaliseField(const HidField& f, std::int64_t raw);

}  // namespace facsrig::input
