#include "session/timeline.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>

#include "core/api.hpp"
#include "core/intensity.hpp"
#include "core/input_file.hpp"
#include "core/strict_json.hpp"
#include "core/timing_json.hpp"
#include "session/text_table.hpp"

namespace facsrig::session {

using nlohmann::json;

core::TargetRequest TimelineRow::request(core::SourceId source) const {
  core::TargetRequest r;
  r.values = values;
  r.speed = speed;
  r.merge = true;
  r.source = source;
  r.envelope = envelope;
  return r;
}

std::uint64_t tickOf(double seconds, int tickHz) {
  return std::uint64_t(std::llround(std::max(0.0, seconds) * tickHz));
}

namespace {

enum class Column { Time, Au, Speed, Onset, Apex, Offset, Easing, Source, Say, Voice, Rate };

struct ColumnSpec {
  Column kind;
  std::string name;
  std::vector<core::ChannelId> channels;  // for AU columns
};

std::string quoted(std::string_view s) { return core::quotedText(s, 40); }

std::optional<Column> knownColumn(std::string_view n) {
  std::string lower(n);
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (lower == "time") return Column::Time;
  if (lower == "speed") return Column::Speed;
  if (lower == "onset") return Column::Onset;
  if (lower == "apex") return Column::Apex;
  if (lower == "offset") return Column::Offset;
  if (lower == "easing") return Column::Easing;
  if (lower == "source") return Column::Source;
  if (lower == "say") return Column::Say;
  if (lower == "voice") return Column::Voice;
  if (lower == "rate") return Column::Rate;
  return std::nullopt;
}

// Rate of a say event: a whole number (its range is the speech plug-in's).
std::optional<int> wholeRate(double v) {
  if (v != std::floor(v) || v < 1 || v > 10000) return std::nullopt;
  return int(v);
}

// One say, voice or rate cell into the row's say event; the reason on failure.
std::string sayCell(TimelineRow& row, Column kind, std::string_view text) {
  if (!row.say) row.say.emplace();
  if (kind == Column::Say) {
    // One pair of double quotes around the text is optional.
    if (text.size() >= 2 && text.front() == '"' && text.back() == '"') text = text.substr(1, text.size() - 2);
    if (trim(text).empty()) return "say: the text is empty";
    row.say->text = std::string(text);
  } else if (kind == Column::Voice) {
    row.say->voice = std::string(text);
  } else {
    auto n = parseNumber(text);
    auto rate = n ? wholeRate(*n) : std::nullopt;
    if (!rate) return "rate must be whole words per minute, got " + quoted(text);
    row.say->rate = *rate;
  }
  return {};
}

// Parses one CSV data row; the reason (with its column) on failure.
std::variant<TimelineRow, std::string> parseRow(const std::vector<ColumnSpec>& cols, const std::vector<TextCell>& cells,
                                                const TextLine& line, const std::string& name) {
  TimelineRow row;
  row.line = line.number;
  bool timed = false;
  core::TargetRequest::Timing timing;
  for (std::size_t i = 0; i < cols.size(); ++i) {
    const ColumnSpec& col = cols[i];
    const TextCell& cell = cells[i];
    const std::string at = placeOf(name, line.number, cell.column) + "field " + col.name + ": ";
    if (cell.text.empty()) {
      if (col.kind == Column::Time) return at + "time is missing";
      continue;
    }
    if (col.kind == Column::Source) continue;  // informative: who made the change when recorded
    if (col.kind == Column::Say || col.kind == Column::Voice || col.kind == Column::Rate) {
      if (std::string e = sayCell(row, col.kind, cell.text); !e.empty()) return at + e;
      continue;
    }
    if (col.kind == Column::Easing) {
      auto e = core::easingByName(cell.text);
      if (!e) return at + "unknown easing " + quoted(cell.text) + " (linear, ease-in, ease-out, ease-in-out)";
      timing.easing = *e;
      timed = true;
      continue;
    }
    if (col.kind == Column::Au) {
      // Numbers 0-5 or the FACS letters A-E, exactly as the API takes them.
      json j;
      if (auto n = parseNumber(cell.text)) j = *n;
      else j = std::string(cell.text);
      auto v = core::parseIntensity(j);
      if (auto* err = std::get_if<std::string>(&v)) return at + *err;
      for (core::ChannelId c : col.channels) row.values.push_back({c, std::get<double>(v)});
      continue;
    }
    auto n = parseNumber(cell.text);
    if (!n) return at + "not a number: " + quoted(cell.text);
    switch (col.kind) {
      case Column::Time:
        if (*n < 0.0 || *n > core::kMaxTimelineSeconds) return at + "time must be 0 to 604800 seconds, got " + quoted(cell.text);
        row.time = *n;
        break;
      case Column::Speed:
        if (*n < 0.0 || *n > 1.0) return at + "speed must be in [0, 1], got " + quoted(cell.text);
        row.speed = *n;
        break;
      case Column::Onset:
      case Column::Apex:
      case Column::Offset:
        if (!core::validEnvelopeSeconds(*n)) return at + "must be " + std::string(core::kEnvelopeSecondsRule) + ", got " + quoted(cell.text);
        (col.kind == Column::Onset ? timing.onset : col.kind == Column::Apex ? timing.apex : timing.offset) = *n;
        timed = true;
        break;
      default:
        break;
    }
  }
  if (row.say && row.say->text.empty()) return placeOf(name, line.number) + "voice or rate without say (the text to speak)";
  if (timed) {
    if (row.speed) return placeOf(name, line.number) + "a row with onset/apex/offset/easing (a timed envelope) has no speed";
    row.envelope = timing;
  }
  return row;
}

}  // namespace

TimelineResult parseTimelineCsv(std::string_view text, const std::string& name, std::vector<std::string>* warnings) {
  Timeline t;
  t.name = name;
  const std::vector<TextLine> lines = splitLines(text);
  bool recording = false;
  std::vector<ColumnSpec> cols;
  std::size_t headerLine = 0;
  for (const TextLine& line : lines) {
    const std::string_view content = trim(line.text);
    if (content.empty()) continue;
    if (content.front() == '#') {
      if (content.substr(0, kRecordingMarker.size()) == kRecordingMarker) recording = true;
      continue;
    }
    const std::vector<TextCell> cells = splitCells(line.text);
    const bool last = &line == &lines.back();
    if (cols.empty()) {
      // The header.
      headerLine = line.number;
      std::set<core::ChannelId> covered;
      bool hasTime = false;
      for (const TextCell& c : cells) {
        const std::string at = placeOf(name, line.number, c.column);
        if (c.text.empty()) return at + "empty column name in the header";
        for (const ColumnSpec& prev : cols)
          if (prev.name == c.text) return at + "column " + quoted(c.text) + " appears twice";
        ColumnSpec spec{Column::Au, std::string(c.text), {}};
        if (auto k = knownColumn(c.text)) {
          spec.kind = *k;
          if (*k == Column::Time) hasTime = true;
        } else if (auto ids = core::resolveAuKey(c.text)) {
          for (core::ChannelId id : *ids)
            if (!covered.insert(id).second)
              return at + "column " + quoted(c.text) + " sets " + core::channel(id).name + ", which another column already sets";
          spec.channels = *ids;
        } else {
          return at + "unknown column " + quoted(c.text) +
                 " (expected time, speed, onset, apex, offset, easing, source, say, voice, rate or an AU such as AU12, AU12L)";
        }
        cols.push_back(std::move(spec));
      }
      if (!hasTime) return placeOf(name, line.number) + "the header has no \"time\" column";
      continue;
    }
    // A row cut short by a crash or kill: only ever the last line, and only
    // when it was not terminated (a recording) or does not have every field.
    const bool cut = last && !line.terminated && (recording || cells.size() != cols.size());
    if (cut) {
      if (warnings)
        warnings->push_back(placeOf(name, line.number) + "damaged last line (cut short, " + std::to_string(cells.size()) +
                            " of " + std::to_string(cols.size()) + " fields); skipped");
      break;
    }
    // The say column as the last one holds the rest of the line, commas and all.
    std::vector<TextCell> joined;
    const std::vector<TextCell>* fields = &cells;
    if (cells.size() > cols.size() && cols.back().kind == Column::Say) {
      joined.assign(cells.begin(), cells.begin() + std::ptrdiff_t(cols.size()));
      joined.back().text = trim(line.text.substr(joined.back().column - 1));
      fields = &joined;
    }
    if (fields->size() != cols.size())
      return placeOf(name, line.number) + std::to_string(cells.size()) + " fields, but the header (line " +
             std::to_string(headerLine) + ") has " + std::to_string(cols.size());
    auto row = parseRow(cols, *fields, line, name);
    if (auto* err = std::get_if<std::string>(&row)) return *err;
    TimelineRow& r = std::get<TimelineRow>(row);
    if (!t.rows.empty() && r.time < t.rows.back().time)
      return placeOf(name, line.number) + "time goes backwards (" + std::string(trim(cells[0].text)) + " s after " +
             std::to_string(t.rows.back().time) + " s on line " + std::to_string(t.rows.back().line) + ")";
    t.rows.push_back(std::move(r));
  }
  if (cols.empty()) return name + ": no header line (expected e.g. \"time,AU12,speed\")";
  return t;
}

namespace {

// "say", "voice", "rate" of a row: a say event.
void parseJsonSay(const json& r, const std::string& path, TimelineRow& row) {
  if (!r.contains("say")) {
    if (r.contains("voice") || r.contains("rate")) throw core::ParseError(path, "voice or rate without say (the text to speak)");
    return;
  }
  TimelineSay say;
  if (!r["say"].is_string() || trim(r["say"].get_ref<const std::string&>()).empty())
    throw core::ParseError(path + "/say", "must be the text to speak (a non-empty string)");
  say.text = r["say"].get<std::string>();
  if (r.contains("voice")) {
    if (!r["voice"].is_string()) throw core::ParseError(path + "/voice", "must be a string (an espeak-ng voice, e.g. \"en-us\")");
    say.voice = r["voice"].get<std::string>();
  }
  if (r.contains("rate")) {
    auto rate = r["rate"].is_number() ? wholeRate(r["rate"].get<double>()) : std::nullopt;
    if (!rate) throw core::ParseError(path + "/rate", "must be whole words per minute");
    say.rate = *rate;
  }
  row.say = std::move(say);
}

TimelineRow parseJsonRow(const json& r, const std::string& path, std::size_t index) {
  if (!r.is_object()) throw core::ParseError(path, "must be an object");
  core::checkKeys(r, path, {"time", "aus", "speed", "onset", "apex", "offset", "easing", "source", "say", "voice", "rate"});
  TimelineRow row;
  row.line = index + 1;
  if (!r.contains("time")) throw core::ParseError(path + "/time", "missing or not " + std::string(core::kTimelineSecondsRule));
  row.time = core::boundedNumber(r["time"], path + "/time", 0.0, core::kMaxTimelineSeconds, core::kTimelineSecondsRule);
  if (r.contains("aus")) row.values = core::Api::parseAus(r["aus"], path + "/aus");
  if (r.contains("speed")) row.speed = core::Api::parseSpeed(r["speed"], path + "/speed");
  row.envelope = core::parseTiming(r, path);
  if (row.envelope && row.speed) throw core::ParseError(path + "/speed", std::string(core::kTimedHasNoSpeed));
  parseJsonSay(r, path, row);
  return row;
}

}  // namespace

TimelineResult parseTimelineJson(std::string_view text, const std::string& name) {
  json doc;
  std::string error;
  if (!core::parseJson(text, doc, &error)) return name + ": " + error;
  if (!doc.is_object()) return name + ": the top level must be an object with \"rows\"";
  try {
    core::checkKeys(doc, "", {"rows", "description", "format"});
  } catch (const core::ParseError& e) {
    return name + ": " + e.what();
  }
  if (!doc.contains("rows") || !doc["rows"].is_array()) return name + ": /rows: missing or not an array";
  Timeline t;
  t.name = name;
  t.json = true;
  const json& rows = doc["rows"];
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string path = core::jsonPath("/rows", std::to_string(i));
    const json& r = rows[i];
    try {
      t.rows.push_back(parseJsonRow(r, path, i));
      if (t.rows.size() > 1 && t.rows.back().time < t.rows[t.rows.size() - 2].time)
        throw core::ParseError(path + "/time", "time goes backwards");
    } catch (const core::ParseError& e) {
      return name + ": " + e.what();
    }
  }
  return t;
}

TimelineResult readTimelineFile(const std::string& path, std::vector<std::string>* warnings) {
  std::string error;
  auto text = core::readInputFile(path, core::kMaxTimelineBytes, "a timeline", &error);
  if (!text) return error;
  const auto first = text->find_first_not_of(" \t\r\n");
  if (first != std::string::npos && (*text)[first] == '{') return parseTimelineJson(*text, path);
  return parseTimelineCsv(*text, path, warnings);
}

std::string placeOfRow(const Timeline& t, const TimelineRow& row) {
  if (t.json) return t.name + ": /rows/" + std::to_string(row.line - 1) + ": ";
  return placeOf(t.name, row.line);
}

std::string checkTimeline(const Timeline& t, const core::AuController& face) {
  for (const TimelineRow& row : t.rows) {
    std::string err = face.check(row.request(core::kApiSource));
    if (!err.empty()) return placeOfRow(t, row) + err;
  }
  return {};
}

bool hasSayEvents(const Timeline& t) {
  return std::any_of(t.rows.begin(), t.rows.end(), [](const TimelineRow& r) { return r.say.has_value(); });
}

std::vector<std::string> dropUnsupported(Timeline& t, const core::AuController& face) {
  std::set<core::ChannelId> dropped;
  for (TimelineRow& row : t.rows)
    std::erase_if(row.values, [&](const core::AuValue& v) {
      if (face.supported(v.channel)) return false;
      dropped.insert(v.channel);
      return true;
    });
  std::vector<std::string> names;
  for (core::ChannelId c : dropped) names.push_back(core::channel(c).name);
  return names;
}

}  // namespace facsrig::session
