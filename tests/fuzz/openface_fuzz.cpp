// libFuzzer target for OpenFace CSVs. Invariants: no crash; times within the
// bounds and in order; intensities 0-5; an error names the file.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "fuzz_support.hpp"
#include "core/limits.hpp"
#include "session/openface.hpp"

using namespace facsrig;
using namespace facsrig::core;
using namespace facsrig::session;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::quietLog();
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> warnings;
  OpenFaceStats stats;
  TimelineResult r = parseOpenFace(text, "fuzz.csv", OpenFaceOptions{}, &stats, &warnings);
  (void)looksLikeOpenFace(text);
  if (auto* e = std::get_if<std::string>(&r)) {
    fuzz::checkError(*e, "fuzz.csv");
    return 0;
  }
  double last = 0.0;
  for (const TimelineRow& row : std::get<Timeline>(r).rows) {
    if (!(row.time >= last && row.time <= kMaxTimelineSeconds)) std::abort();
    last = row.time;
    for (const AuValue& v : row.values)
      if (!(v.value >= 0.0 && v.value <= 5.0)) std::abort();
  }
  return 0;
}
