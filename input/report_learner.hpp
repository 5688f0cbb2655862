// hid-learn's logic, apart from any device: given a device's input reports,
// which bytes and bits change when the user moves a control, a guess at the
// fields they form, and a mapping skeleton for them.
#pragma once

#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "input/hid_field.hpp"

namespace facsrig::input {

// One byte of a report that differs from the previous report.
struct ByteChange {
  int report;   // report id (the first byte when `numbered`)
  int byte;
  std::uint8_t before, after;
  std::uint8_t bits() const { return std::uint8_t(before ^ after); }
};

// The bytes that differ between two reports of the same id (shorter one padded with zeros).
std::vector<ByteChange> diffReports(std::span<const std::uint8_t> before, std::span<const std::uint8_t> after, bool numbered);
// "byte 3: 00 -> 7f (bits 0-6)"
std::string describeChange(const ByteChange& c);

class ReportLearner {
 public:
  explicit ReportLearner(bool numbered) : numbered_(numbered) {}
  // Returns what changed against the previous report of the same id.
  std::vector<ByteChange> feed(std::span<const std::uint8_t> report);

  // Candidate fields from every bit that has changed since the first report:
  // a byte whose changes only ever flipped one bit at a time holds buttons
  // (one field per bit), other bytes are 8-bit fields, and bytes that moved
  // together with their neighbour 16-bit fields.
  std::vector<HidField> fields() const;
  // A mapping file (format version 1) describing those fields, with one
  // bank binding each to a placeholder AU to edit.
  nlohmann::json skeleton(std::uint16_t vid, std::uint16_t pid, const std::string& name) const;
  std::size_t reportsSeen() const { return seen_; }

 private:
  struct PerId {
    std::vector<std::uint8_t> first, last, changed;  // changed: OR of every bit that moved
    std::vector<int> together;  // reports in which byte i and i+1 moved at once (a wide field)
    std::vector<bool> multi;    // byte i once changed several bits at once (not a set of buttons)
    std::size_t size = 0;
  };
  bool numbered_;
  std::map<int, PerId> ids_;
  std::size_t seen_ = 0;
};

}  // namespace facsrig::input
