// libFuzzer target for rig profiles. Invariants: no crash; an error names the
// file; a profile that parses evaluates a full face to finite weights.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "fuzz_support.hpp"
#include "core/rig_profile.hpp"

using namespace facsrig;
using namespace facsrig::core;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::quietLog();
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto r = RigProfile::parse(text, "fuzz.json");
  if (auto* e = std::get_if<std::string>(&r)) {
    fuzz::checkError(*e, "fuzz.json");
    return 0;
  }
  FaceState s;
  s.output.assign(channelCount(), 5.0);
  s.idleValue.fill(1.0);
  s.idleGain.fill(1.0);
  for (float w : std::get<RigProfile>(r).evaluate(s).weights)
    if (!std::isfinite(w)) std::abort();
  return 0;
}
