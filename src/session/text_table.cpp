#include "session/text_table.hpp"

#include <charconv>
#include <cmath>

#include "core/input_file.hpp"
#include "core/limits.hpp"

namespace facsrig::session {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::vector<TextLine> splitLines(std::string_view text) {
  std::vector<TextLine> lines;
  std::size_t start = 0, number = 1;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    const bool terminated = end != std::string_view::npos;
    std::string_view line = text.substr(start, terminated ? end - start : std::string_view::npos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back({line, number++, terminated});
    if (!terminated) break;
    start = end + 1;
  }
  return lines;
}

std::vector<TextCell> splitCells(std::string_view line) {
  std::vector<TextCell> cells;
  std::size_t start = 0;
  for (;;) {
    const std::size_t end = line.find(',', start);
    std::string_view raw = line.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start);
    std::size_t lead = 0;
    while (lead < raw.size() && (raw[lead] == ' ' || raw[lead] == '\t')) ++lead;
    cells.push_back({trim(raw), start + lead + 1});
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  return cells;
}

std::optional<double> parseNumber(std::string_view cell) {
  if (cell.empty()) return std::nullopt;
  if (cell.front() == '+') cell.remove_prefix(1);
  double v = 0.0;
  auto [ptr, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
  if (ec != std::errc{} || ptr != cell.data() + cell.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<std::string> readTextFile(const std::string& path, std::string* error) {
  return core::readInputFile(path, core::kMaxOpenFaceBytes, "a timeline or OpenFace CSV", error);
}

std::string placeOf(const std::string& name, std::size_t line, std::size_t column) {
  std::string s = name + ":" + std::to_string(line);
  if (column) s += ":" + std::to_string(column);
  return s + ": ";
}

}  // namespace facsrig::session
