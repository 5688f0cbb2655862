#include "openface.hpp"

#include <algorithm>
#include <cctype>
#include <map>

#include "input_file.hpp"
#include "intensity.hpp"
#include "limits.hpp"
#include "parse_error.hpp"
#include "text_table.hpp"

namespace facsrig {

namespace {

struct AuColumn {
  std::size_t index;
  std::string name;
  std::vector<ChannelId> channels;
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
  const TextLine& headerLine = lines[i];
  const std::vector<TextCell> header = splitCells(headerLine.text);

  std::map<std::string, std::size_t, std::less<>> byName;
  for (std::size_t c = 0; c < header.size(); ++c) byName.emplace(std::string(header[c].text), c);
  auto find = [&](std::string_view n) -> std::optional<std::size_t> {
    auto it = byName.find(n);
    return it == byName.end() ? std::nullopt : std::optional(it->second);
  };
  const auto timestamp = find("timestamp");
  if (!timestamp)
    return placeOf(name, headerLine.number) + "no \"timestamp\" column: is this an OpenFace 2.x output CSV?";
  const auto success = find("success"), confidence = find("confidence"), faceId = find("face_id");

  // AU columns: intensities where OpenFace gives them, presence otherwise.
  std::map<int, AuColumn> aus;
  for (std::size_t c = 0; c < header.size(); ++c) {
    auto au = auColumnName(header[c].text);
    if (!au) continue;
    auto ids = resolveAuKey("AU" + std::to_string(au->first));
    if (!ids) {
      if (warnings) warnings->push_back(placeOf(name, headerLine.number, header[c].column) + "column " +
                                        std::string(header[c].text) + ": AU unknown to facsrig; ignored");
      continue;
    }
    auto it = aus.find(au->first);
    if (au->second == 'r') {
      aus[au->first] = AuColumn{c, std::string(header[c].text), *ids, false};
    } else if (it == aus.end()) {
      aus[au->first] = AuColumn{c, std::string(header[c].text), *ids, true};
    }
  }
  if (aus.empty()) return placeOf(name, headerLine.number) + "no AU columns (AUxx_r or AUxx_c) in the header";
  for (const auto& [_, col] : aus) stats.aus.push_back(col.name);

  std::optional<double> firstFace;
  double lastTime = -1.0;
  for (++i; i < lines.size(); ++i) {
    const TextLine& line = lines[i];
    if (trim(line.text).empty()) continue;
    const std::vector<TextCell> cells = splitCells(line.text);
    if (cells.size() != header.size()) {
      if (i + 1 == lines.size() && !line.terminated) {
        if (warnings)
          warnings->push_back(placeOf(name, line.number) + "damaged last line (cut short, " +
                              std::to_string(cells.size()) + " of " + std::to_string(header.size()) + " fields); skipped");
        break;
      }
      return placeOf(name, line.number) + std::to_string(cells.size()) + " fields, but the header (line " +
             std::to_string(headerLine.number) + ") has " + std::to_string(header.size());
    }
    std::string bad;
    auto number = [&](std::size_t c, double& out) {
      auto v = parseNumber(cells[c].text);
      if (!v)
        bad = placeOf(name, line.number, cells[c].column) + "column " + std::string(header[c].text) +
              ": not a number: " + quotedText(cells[c].text);
      out = v.value_or(0.0);
      return v.has_value();
    };
    ++stats.rows;
    double time = 0.0;
    if (!number(*timestamp, time)) return bad;
    if (time < 0.0 || time > kMaxTimelineSeconds)
      return placeOf(name, line.number, cells[*timestamp].column) + "column timestamp: must be " + std::string(kTimelineSecondsRule) + ", got " +
             quotedText(cells[*timestamp].text);
    if (time < lastTime)
      return placeOf(name, line.number, cells[*timestamp].column) + "column timestamp: time goes backwards";
    if (faceId) {
      double face = 0.0;
      if (!number(*faceId, face)) return bad;
      if (!firstFace) firstFace = face;
      if (face != *firstFace) {
        ++stats.otherFaces;
        continue;
      }
    }
    lastTime = time;
    if (success) {
      double ok = 0.0;
      if (!number(*success, ok)) return bad;
      if (ok == 0.0) {
        ++stats.failed;
        continue;
      }
    }
    if (confidence) {
      double conf = 0.0;
      if (!number(*confidence, conf)) return bad;
      if (conf < options.minConfidence) {
        ++stats.lowConfidence;
        continue;
      }
    }
    TimelineRow row;
    row.time = time;
    row.line = line.number;
    row.speed = options.speed;
    for (const auto& [_, col] : aus) {
      double v = 0.0;
      if (!number(col.index, v)) return bad;
      const double value = col.presence ? (v >= 0.5 ? options.presenceIntensity : 0.0) : std::clamp(v, 0.0, kMaxIntensity);
      for (ChannelId c : col.channels) row.values.push_back({c, value});
    }
    t.rows.push_back(std::move(row));
    ++stats.used;
  }
  // The performance lasts until its last frame, even when that frame was not usable.
  if (lastTime > t.duration()) {
    TimelineRow end;
    end.time = lastTime;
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
  auto text = readInputFile(path, kMaxOpenFaceBytes, "an OpenFace CSV", &error);
  if (!text) return error;
  return parseOpenFace(*text, path, options, stats, warnings);
}

}  // namespace facsrig
