// Reading a whole input file, bounded and typed: regular files only (a FIFO,
// a directory or a device such as /dev/zero is refused before any read), at
// most `maxBytes` (the stated limit for its kind, limits.hpp), every failure
// naming the file and saying why (errno):
//   "face.csv: cannot open file: Permission denied"
//   "face.csv: cannot open file: Is a directory"
//   "face.csv: file too large: 300000000 bytes, the limit for a timeline is 268435456"
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace facsrig::core {

// `what` names the kind in the size message ("a timeline", "a rig profile").
std::optional<std::string> readInputFile(const std::string& path, std::uint64_t maxBytes, std::string_view what,
                                         std::string* error);

}  // namespace facsrig::core
