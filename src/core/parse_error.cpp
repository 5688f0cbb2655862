#include "core/parse_error.hpp"

namespace facsrig::core {

ParseError::ParseError(std::string where, std::string reason)
    : std::runtime_error(printable(where.empty() ? std::string("/") : where) + ": " + printable(reason)),
      where_(std::move(where)),
      reason_(std::move(reason)) {}

ParseError::ParseError(std::string reason) : std::runtime_error(printable(reason)), reason_(std::move(reason)) {}

std::string printable(std::string_view text, std::size_t max) {
  std::string out;
  const bool cut = text.size() > max;
  if (cut) text = text.substr(0, max);
  out.reserve(text.size());
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && c != 0x7f) {
      out += ch;
      continue;
    }
    switch (c) {
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      case 0x1b: out += "\\e"; break;
      default: {
        static constexpr char kHex[] = "0123456789abcdef";
        out += "\\x";
        out += kHex[c >> 4];
        out += kHex[c & 15];
      }
    }
  }
  if (cut) out += "...";
  return out;
}

std::string quotedText(std::string_view text, std::size_t max) { return "\"" + printable(text, max) + "\""; }

}  // namespace facsrig::core
