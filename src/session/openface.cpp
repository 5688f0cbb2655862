#include "session/openface.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <variant>

#include "core/input_file.hpp"
#include "core/intensity.hpp"
#include "core/limits.hpp"
#include "core/parse_error.hpp"
#include "session/text_table.hpp"

namespace facsrig::session {

namespace {

struct AuColumn {
  std::size_t index;
  std::string name;
  std::vector<core::ChannelId> channels;
  bool presence;  // _c column standing in for a missing _r
};

// "AU01_r" -> 1 and 'r'; nothing for other names.
std::optional<std::pair<int, char>> auColumnName(std::string_view n) {
  if (n.size() < 5 || (n[0] != 'A' && n[0] != 'a') || (n[1] != 'U' && n[1] != 'u') || n[n.size() - 2] != '_')
    return std::nullopt;
  const char kind = char(std::tolower(static_cast<unsigned char>(n.back())));
  if (kind != 'r' && kind != 'c') return std::nullopt;
  auto code = parseNumber(n.substr(2, n.size() - 4));
  if (!code || *code != double(int(*code))) return std::nullopt;
  return std::pair{int(*code), kind};
}

// The columns an OpenFace header names: time, tracking quality, face, AUs.
struct OpenFaceHeader {
  const TextLine* line = nullptr;
  std::vector<TextCell> cells;
  std::optional<std::size_t> timestamp, success, confidence, faceId;
  std::map<int, AuColumn> aus;
};

// The header and its AU columns: intensities where OpenFace gives them,
// presence otherwise; an error message when the file is not OpenFace's.
std::variant<OpenFaceHeader, std::string> readHeader(const TextLine& line, const std::string& name,
                                                     std::vector<std::string>* warnings) {
  OpenFaceHeader h;
  h.line = &line;
  h.cells = splitCells(line.text);
  std::map<std::string, std::size_t, std::less<>> byName;
  for (std::size_t c = 0; c < h.cells.size(); ++c) byName.emplace(std::string(h.cells[c].text), c);
  auto find = [&](std::string_view n) -> std::optional<std::size_t> {
    auto it = byName.find(n);
    return it == byName.end() ? std::nullopt : std::optional(it->second);
  };
  h.timestamp = find("timestamp");
  if (!h.timestamp) return placeOf(name, line.number) + "no \"timestamp\" column: is this an OpenFace 2.x output CSV?";
  h.success = find("success");
  h.confidence = find("confidence");
  h.faceId = find("face_id");
  for (std::size_t c = 0; c < h.cells.size(); ++c) {
    auto au = auColumnName(h.cells[c].text);
    if (!au) continue;
    auto ids = core::resolveAuKey("AU" + std::to_string(au->first));
    if (!ids) {
      if (warnings) warnings->push_back(placeOf(name, line.number, h.cells[c].column) + "column " +
                                        std::string(h.cells[c].text) + ": AU unknown to facsrig; ignored");
      continue;
    }
    if (au->second == 'r')
      h.aus[au->first] = AuColumn{c, std::string(h.cells[c].text), *ids, false};
    else if (!h.aus.count(au->first))
      h.aus[au->first] = AuColumn{c, std::string(h.cells[c].text), *ids, true};
  }
  if (h.aus.empty()) return placeOf(name, line.number) + "no AU columns (AUxx_r or AUxx_c) in the header";
  return h;
}

// What became of one data line.
enum class RowFate { used, otherFace, failed, lowConfidence };

// Reads one data line into a timeline row, or says why it is skipped; an
// error message for a line that is wrong.
class RowReader {
 public:
  RowReader(const OpenFaceHeader& h, const std::string& name, const OpenFaceOptions& options)
      : h_(h), name_(name), options_(options) {}

  std::variant<RowFate, std::string> read(const TextLine& line, const std::vector<TextCell>& cells, TimelineRow& row) {
    line_ = &line;
    cells_ = &cells;
    double time = 0.0;
    if (!number(*h_.timestamp, time)) return bad_;
    const std::size_t tc = cells[*h_.timestamp].column;
    if (time < 0.0 || time > core::kMaxTimelineSeconds)
      return placeOf(name_, line.number, tc) + "column timestamp: must be " + std::string(core::kTimelineSecondsRule) +
             ", got " + core::quotedText(cells[*h_.timestamp].text);
    if (time < lastTime_) return placeOf(name_, line.number, tc) + "column timestamp: time goes backwards";
    if (h_.faceId) {
      double face = 0.0;
      if (!number(*h_.faceId, face)) return bad_;
      if (!firstFace_) firstFace_ = face;
      if (face != *firstFace_) return RowFate::otherFace;
    }
    lastTime_ = time;
    double quality = 0.0;
    if (h_.success && !number(*h_.success, quality)) return bad_;
    if (h_.success && quality == 0.0) return RowFate::failed;
    if (h_.confidence && !number(*h_.confidence, quality)) return bad_;
    if (h_.confidence && quality < options_.minConfidence) return RowFate::lowConfidence;
    row.time = time;
    row.line = line.number;
    row.speed = options_.speed;
    for (const auto& [_, col] : h_.aus) {
      double v = 0.0;
      if (!number(col.index, v)) return bad_;
      const double value =
          col.presence ? (v >= 0.5 ? options_.presenceIntensity : 0.0) : std::clamp(v, 0.0, core::kMaxIntensity);
      for (core::ChannelId c : col.channels) row.values.push_back({c, value});
    }
    return RowFate::used;
  }

  double lastTime() const { return lastTime_; }

 private:
  bool number(std::size_t c, double& out) {
    auto v = parseNumber((*cells_)[c].text);
    if (!v)
      bad_ = placeOf(name_, line_->number, (*cells_)[c].column) + "column " + std::string(h_.cells[c].text) +
             ": not a number: " + core::quotedText((*cells_)[c].text);
    out = v.value_or(0.0);
    return v.has_value();
  }

  const OpenFaceHeader& h_;
  const std::string& name_;
  const OpenFaceOptions& options_;
  const TextLine* line_ = nullptr;
  const std::vector<TextCell>* cells_ = nullptr;
  std::string bad_;
  std::optional<double> firstFace_;
  double lastTime_ = -1.0;
};

}  // namespace

TimelineResult parseOpenFace(std::string_view text, const std::string& name, const OpenFaceOptions& options,
                             OpenFaceStats* statsOut, std::vector<std::string>* warnings) {
  OpenFaceStats stats;
  Timeline t;
  t.name = name;
  const std::vector<TextLine> lines = splitLines(text);
  std::size_t i = 0;
  while (i < lines.size() && trim(lines[i].text).empty()) ++i;
  if (i == lines.size()) return name + ": empty file (expected an OpenFace CSV header)";
  auto header = readHeader(lines[i], name, warnings);
  if (auto* e = std::get_if<std::string>(&header)) return *e;
  const OpenFaceHeader& h = std::get<OpenFaceHeader>(header);
  for (const auto& [_, col] : h.aus) stats.aus.push_back(col.name);

  RowReader reader(h, name, options);
  for (++i; i < lines.size(); ++i) {
    const TextLine& line = lines[i];
    if (trim(line.text).empty()) continue;
    const std::vector<TextCell> cells = splitCells(line.text);
    if (cells.size() != h.cells.size()) {
      if (i + 1 == lines.size() && !line.terminated) {
        if (warnings)
          warnings->push_back(placeOf(name, line.number) + "damaged last line (cut short, " +
                              std::to_string(cells.size()) + " of " + std::to_string(h.cells.size()) +
                              " fields); skipped");
        break;
      }
      return placeOf(name, line.number) + std::to_string(cells.size()) + " fields, but the header (line " +
             std::to_string(h.line->number) + ") has " + std::to_string(h.cells.size());
    }
    ++stats.rows;
    TimelineRow row;
    auto fate = reader.read(line, cells, row);
    if (auto* e = std::get_if<std::string>(&fate)) return *e;
    switch (std::get<RowFate>(fate)) {
      case RowFate::used: t.rows.push_back(std::move(row)); ++stats.used; break;
      case RowFate::otherFace: ++stats.otherFaces; break;
      case RowFate::failed: ++stats.failed; break;
      case RowFate::lowConfidence: ++stats.lowConfidence; break;
    }
  }
  // The performance lasts until its last frame, even when that frame was not usable.
  if (reader.lastTime() > t.duration()) {
    TimelineRow end;
    end.time = reader.lastTime();
    end.line = lines.back().number;
    t.rows.push_back(end);
  }
  if (statsOut) *statsOut = std::move(stats);
  return t;
}

bool looksLikeOpenFace(std::string_view text) {
  const std::vector<TextLine> lines = splitLines(text.substr(0, 65536));
  for (const TextLine& l : lines) {
    if (trim(l.text).empty()) continue;
    bool timestamp = false, au = false;
    for (const TextCell& c : splitCells(l.text)) {
      timestamp = timestamp || c.text == "timestamp";
      au = au || auColumnName(c.text).has_value();
    }
    return timestamp && au;
  }
  return false;
}

TimelineResult readOpenFace(const std::string& path, const OpenFaceOptions& options, OpenFaceStats* stats,
                            std::vector<std::string>* warnings) {
  std::string error;
  auto text = core::readInputFile(path, core::kMaxOpenFaceBytes, "an OpenFace CSV", &error);
  if (!text) return error;
  return parseOpenFace(*text, path, options, stats, warnings);
}

}  // namespace facsrig::session
