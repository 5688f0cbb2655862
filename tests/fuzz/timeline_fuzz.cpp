// libFuzzer target for timelines: CSV and JSON (chosen by the first byte, as
// readTimelineFile does). Invariants: no crash; rows in time order within the
// bounds; envelopes within 0-3600 s; an error names the file.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "fuzz_support.hpp"
#include "core/limits.hpp"
#include "session/timeline.hpp"

using namespace facsrig;
using namespace facsrig::core;
using namespace facsrig::session;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::quietLog();
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> warnings;
  const auto first = text.find_first_not_of(" \t\r\n");
  TimelineResult r = first != std::string_view::npos && text[first] == '{' ? parseTimelineJson(text, "fuzz.json")
                                                                            : parseTimelineCsv(text, "fuzz.csv", &warnings);
  if (auto* e = std::get_if<std::string>(&r)) {
    fuzz::checkError(*e, "fuzz.");
    return 0;
  }
  double last = 0.0;
  for (const TimelineRow& row : std::get<Timeline>(r).rows) {
    if (!(row.time >= last && row.time <= kMaxTimelineSeconds)) std::abort();
    last = row.time;
    if (row.envelope && (row.envelope->onset > kMaxEnvelopeSeconds || row.envelope->offset > kMaxEnvelopeSeconds)) std::abort();
    for (const AuValue& v : row.values)
      if (!(v.value >= 0.0 && v.value <= 5.0)) std::abort();
  }
  return 0;
}
