// Shared by the libFuzzer targets: a silent log, and the invariant every
// parser keeps (an error is one printable line naming the input).
#pragma once

#include <cstdlib>
#include <string>
#include <string_view>

#include "log.hpp"

namespace facsrig::fuzz {

inline void quietLog() {
  static const bool once = [] {
    setLogSink([](LogLevel, std::string_view) {});
    return true;
  }();
  (void)once;
}

// An error must name the input and be a single line without control characters.
inline void checkError(const std::string& error, std::string_view name) {
  if (error.rfind(std::string(name), 0) != 0) std::abort();
  for (char c : error)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) std::abort();
}

}  // namespace facsrig::fuzz
