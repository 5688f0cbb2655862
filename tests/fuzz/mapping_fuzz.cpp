// libFuzzer target for device mapping files. Invariants: no crash; an error
// names the file.
#include <cstdint>
#include <string_view>

#include "fuzz_support.hpp"
#include "input/mapping.hpp"

using namespace facsrig;
using namespace facsrig::core;
using namespace facsrig::input;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::quietLog();
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto r = parseMapping(text, "fuzz.json");
  if (auto* e = std::get_if<std::string>(&r)) fuzz::checkError(*e, "fuzz.json");
  return 0;
}
