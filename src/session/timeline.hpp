// Timelines: AU targets at given times, the format of scripted stimuli and of
// recordings (docs/sessions.md).
//
// CSV form: '#' comment lines, a header with a `time` column (seconds) and one
// column per AU key ("AU12" = both sides, "AU12L", "AU26"), optional `speed`,
// `onset`, `apex`, `offset`, `easing` and `source` columns. Each row is one
// merged target request: a blank cell leaves that channel as it is. Say
// events: `say` (the text; as the last column it may hold commas), `voice`
// and `rate` columns.
// JSON form: {"rows": [{"time": 0.5, "aus": {"AU12": 3}, "speed": 0.2}, ...]};
// a say event: {"time": 1, "say": "Hello.", "voice": "en-us", "rate": 160}.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/au_controller.hpp"

namespace facsrig::session {

// A say event: the speech plug-in speaks `text` from the row's time
// (docs/speech.md). Checked fully (voice, text limit, rate) by the speech
// plug-in before anything plays.
struct TimelineSay {
  std::string text;
  std::string voice;        // empty: the speech plug-in's default voice
  std::optional<int> rate;  // words per minute; default: speech's
};

struct TimelineRow {
  double time = 0.0;                  // seconds from the start of the timeline
  std::vector<core::AuValue> values;  // channels this row sets; others keep their targets
  std::optional<double> speed;        // per 1/60 s (OpenFACS); default: the engine's
  std::optional<core::TargetRequest::Timing> envelope;  // a timed envelope instead of a speed
  std::optional<TimelineSay> say;  // speech from this row's time
  std::size_t line = 0;          // CSV line or JSON row index (1-based), for messages

  core::TargetRequest request(core::SourceId source) const;
};

struct Timeline {
  std::string name;               // file name, for messages
  std::vector<TimelineRow> rows;  // in time order
  bool json = false;              // rows are numbered by index, not by line
  // The time of the last row: a row with only blank cells marks an end.
  double duration() const { return rows.empty() ? 0.0 : rows.back().time; }
};

// Problems that do not stop reading (a damaged tail) are appended to `warnings`.
using TimelineResult = std::variant<Timeline, std::string>;

TimelineResult parseTimelineCsv(std::string_view text, const std::string& name, std::vector<std::string>* warnings);
TimelineResult parseTimelineJson(std::string_view text, const std::string& name);
// By content: JSON when the first non-blank character is '{', CSV otherwise.
TimelineResult readTimelineFile(const std::string& path, std::vector<std::string>* warnings);

// "file:line: " (CSV) or "file: /rows/N: " (JSON) for messages about a row.
std::string placeOfRow(const Timeline& t, const TimelineRow& row);

// The simulation tick a time falls on: round(seconds * tickHz).
std::uint64_t tickOf(double seconds, int tickHz);

// Checks every row against a face (its supported channels); the first problem
// as "file:line: reason", empty when the timeline can play on it.
std::string checkTimeline(const Timeline& t, const core::AuController& face);
// Removes values for channels the face does not show (for retargeting human
// performances onto a face with fewer AUs); returns the names dropped.
std::vector<std::string> dropUnsupported(Timeline& t, const core::AuController& face);

// True when a row of `t` says something.
bool hasSayEvents(const Timeline& t);

// The comment that marks a file as a recording: its unterminated last line is a
// cut row (from a crash or kill), skipped with a warning.
inline constexpr std::string_view kRecordingMarker = "# facsrig recording";

}  // namespace facsrig::session
