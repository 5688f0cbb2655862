// AU lists as written on the command line: "AU1=3,AU2=C,AU12L=2.5".
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "core/au_controller.hpp"

namespace facsrig::core {

// Parses a comma-separated KEY=INTENSITY list (keys as resolveAuKey takes
// them, intensities 0-5 or A-E). Errors name the item: "'AU99=3': unknown AU".
std::variant<std::vector<AuValue>, std::string> parseAuList(const std::string& text);

// "WxH" -> width, height (1-8192 each).
bool parseSize(const std::string& text, int& width, int& height, std::string* error);

}  // namespace facsrig::core
