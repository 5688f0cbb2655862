#include "plugins/streams/osc_codec.hpp"

#include <lo/lo.h>

#include <cmath>
#include <cstring>
#include <memory>

namespace facsrig::plugins::streams {
namespace {

std::uint32_t readBigEndian32(const char* p) {
  unsigned char b[4];
  std::memcpy(b, p, 4);
  return std::uint32_t(b[0]) << 24 | std::uint32_t(b[1]) << 16 | std::uint32_t(b[2]) << 8 | b[3];
}

void appendBigEndian32(std::string& out, std::uint32_t v) {
  const char b[4] = {char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
  out.append(b, 4);
}

// liblo's arguments sit at 4-byte offsets inside an 8-aligned union type:
// read them through memcpy, never through the lo_arg pointer (UBSan).
template <class T>
T argValue(const lo_arg* a) {
  T v;
  std::memcpy(&v, reinterpret_cast<const char*>(a), sizeof v);
  return v;
}

bool decodeMessage(std::string_view data, std::vector<OscMessage>& out, std::string* error) {
  const std::size_t nul = data.find('\0');
  if (data.empty() || data.front() != '/' || nul == std::string_view::npos) {
    *error = "not an OSC message (no address)";
    return false;
  }
  std::vector<char> copy(data.begin(), data.end());  // liblo takes a mutable buffer
  int result = 0;
  std::unique_ptr<std::remove_pointer_t<lo_message>, void (*)(lo_message)> m(
      lo_message_deserialise(copy.data(), copy.size(), &result), lo_message_free);
  if (!m) {
    *error = "malformed OSC message (liblo error " + std::to_string(result) + ")";
    return false;
  }
  OscMessage msg;
  msg.path.assign(data.substr(0, nul));
  const char* types = lo_message_get_types(m.get());
  const int argc = lo_message_get_argc(m.get());
  if (argc < 0 || std::size_t(argc) > kOscMaxArgs) {
    *error = msg.path + ": more than " + std::to_string(kOscMaxArgs) + " arguments";
    return false;
  }
  lo_arg** argv = lo_message_get_argv(m.get());
  for (int k = 0; k < argc; ++k) {
    OscArg a;
    a.type = types[k];
    switch (a.type) {
      case 'i': a.number = argValue<std::int32_t>(argv[k]); break;
      case 'h': a.number = double(argValue<std::int64_t>(argv[k])); break;
      case 'f': a.number = argValue<float>(argv[k]); break;
      case 'd': a.number = argValue<double>(argv[k]); break;
      case 'T': a.number = 1; break;
      case 'F': a.number = 0; break;
      case 's':
      case 'S': a.text = reinterpret_cast<const char*>(argv[k]); break;
      default:
        *error = msg.path + ": argument " + std::to_string(k + 1) + " has unsupported OSC type '" +
                 std::string(1, a.type) + "'";
        return false;
    }
    if (a.isNumber() && !std::isfinite(a.number)) {
      *error = msg.path + ": argument " + std::to_string(k + 1) + " is not a finite number";
      return false;
    }
    msg.args.push_back(std::move(a));
  }
  if (out.size() >= kOscMaxMessages) {
    *error = "more than " + std::to_string(kOscMaxMessages) + " messages in one packet";
    return false;
  }
  out.push_back(std::move(msg));
  return true;
}

bool decodePacket(std::string_view data, std::vector<OscMessage>& out, std::string* error, std::size_t depth) {
  static constexpr std::string_view kBundle("#bundle\0", 8);
  if (data.substr(0, 8) != kBundle) return decodeMessage(data, out, error);
  if (depth >= kOscMaxDepth) {
    *error = "bundles nested deeper than " + std::to_string(kOscMaxDepth);
    return false;
  }
  if (data.size() < 16) {
    *error = "bundle shorter than its header";
    return false;
  }
  std::size_t at = 16;  // "#bundle\0" and the 8-byte time tag
  while (at < data.size()) {
    if (data.size() - at < 4) {
      *error = "bundle element size cut short at byte " + std::to_string(at);
      return false;
    }
    const std::uint32_t size = readBigEndian32(data.data() + at);
    at += 4;
    if (size == 0 || size % 4 != 0 || size > data.size() - at) {
      *error = "bundle element at byte " + std::to_string(at - 4) + " has bad size " + std::to_string(size);
      return false;
    }
    if (!decodePacket(data.substr(at, size), out, error, depth + 1)) return false;
    at += size;
  }
  return true;
}

lo_message toLo(const OscMessage& m) {
  lo_message lo = lo_message_new();
  for (const OscArg& a : m.args) {
    switch (a.type) {
      case 'i': lo_message_add_int32(lo, std::int32_t(a.number)); break;
      case 'd': lo_message_add_double(lo, a.number); break;
      case 's':
      case 'S': lo_message_add_string(lo, a.text.c_str()); break;
      case 'T': lo_message_add_true(lo); break;
      case 'F': lo_message_add_false(lo); break;
      default: lo_message_add_float(lo, float(a.number)); break;
    }
  }
  return lo;
}

}  // namespace

bool decodeOsc(std::string_view packet, std::vector<OscMessage>& out, std::string* error) {
  out.clear();
  if (packet.size() % 4 != 0) {
    *error = "OSC packet size " + std::to_string(packet.size()) + " is not a multiple of 4";
    return false;
  }
  if (!decodePacket(packet, out, error, 0)) {
    out.clear();
    return false;
  }
  return true;
}

std::string encodeOsc(const OscMessage& message) {
  lo_message lo = toLo(message);
  std::size_t size = lo_message_length(lo, message.path.c_str());
  std::string out(size, '\0');
  lo_message_serialise(lo, message.path.c_str(), out.data(), &size);
  lo_message_free(lo);
  out.resize(size);
  return out;
}

std::string encodeOscBundle(const std::vector<OscMessage>& messages) {
  std::string out("#bundle\0", 8);
  out.append("\0\0\0\0\0\0\0\1", 8);  // time tag: immediately
  for (const OscMessage& m : messages) {
    const std::string element = encodeOsc(m);
    appendBigEndian32(out, std::uint32_t(element.size()));
    out += element;
  }
  return out;
}

}  // namespace facsrig::plugins::streams
