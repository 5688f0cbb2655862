// Shared by the libFuzzer targets: a silent log, and the invariant every
// parser keeps (an error is one printable line naming the input).
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "core/log.hpp"

namespace facsrig::fuzz {

inline void quietLog() {
  static const bool once = [] {
    core::setLogSink([](core::LogLevel, std::string_view) {});
    return true;
  }();
  (void)once;
}

// An error must name the input and be a single line without control characters.
inline void checkError(const std::string& error, std::string_view name) {
  bool bad = error.rfind(std::string(name), 0) != 0;
  for (char c : error) bad = bad || static_cast<unsigned char>(c) < 0x20 || c == 0x7f;
  if (!bad) return;
  std::fprintf(stderr, "bad error message: [%s]\n", error.c_str());
  std::abort();
}

}  // namespace facsrig::fuzz
