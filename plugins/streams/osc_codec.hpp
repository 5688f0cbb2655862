// OSC packets in and out, through liblo's message (de)serialiser. A packet is
// decoded whole (a bundle with all its messages, nested at most kMaxDepth
// deep, at most kMaxMessages) or refused whole, so nothing applies in part.
// Bundles are applied on arrival: their time tags are not scheduled.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace facsrig::plugins::streams {

struct OscArg {
  char type = 'f';     // i h f d (numbers), T F (true, false), s S (text)
  double number = 0;   // numbers, and 1/0 for T/F
  std::string text;
  bool isNumber() const { return type == 'i' || type == 'h' || type == 'f' || type == 'd'; }
  bool isText() const { return type == 's' || type == 'S'; }
  bool isBool() const { return type == 'T' || type == 'F'; }
};

struct OscMessage {
  std::string path;
  std::vector<OscArg> args;
};

inline constexpr std::size_t kOscMaxDepth = 4;
inline constexpr std::size_t kOscMaxMessages = 512;
inline constexpr std::size_t kOscMaxArgs = 256;

// Decodes a packet; on failure returns false with the reason, `out` cleared.
bool decodeOsc(std::string_view packet, std::vector<OscMessage>& out, std::string* error);

// One message, or many in one bundle (time tag "immediately").
std::string encodeOsc(const OscMessage& message);
std::string encodeOscBundle(const std::vector<OscMessage>& messages);

// Argument builders for encoding.
inline OscArg oscFloat(double v) { return {'f', v, {}}; }
inline OscArg oscInt(std::int32_t v) { return {'i', double(v), {}}; }
inline OscArg oscString(std::string s) { return {'s', 0, std::move(s)}; }

}  // namespace facsrig::plugins::streams
