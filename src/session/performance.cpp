#include "session/performance.hpp"

#include <cstdio>

#include "session/text_table.hpp"

namespace facsrig::session {

std::variant<Performance, std::string> loadPerformance(const std::string& path, PerformanceKind kind,
                                                       const OpenFaceOptions& openface, const std::string& command) {
  std::string error;
  auto text = readTextFile(path, &error);
  if (!text) return error;
  Performance p;
  p.openface = kind == PerformanceKind::OpenFace || (kind == PerformanceKind::Detect && looksLikeOpenFace(*text));
  TimelineResult r;
  if (p.openface) {
    r = parseOpenFace(*text, path, openface, &p.stats, &p.warnings);
  } else {
    const auto first = text->find_first_not_of(" \t\r\n");
    r = first != std::string::npos && (*text)[first] == '{' ? parseTimelineJson(*text, path)
                                                             : parseTimelineCsv(*text, path, &p.warnings);
    if (auto* err = std::get_if<std::string>(&r); err && looksLikeOpenFace(*text))
      *err += "\n  (this looks like OpenFace output: use " + command + " --openface " + path + ")";
  }
  if (auto* err = std::get_if<std::string>(&r)) return std::move(*err);
  p.timeline = std::get<Timeline>(std::move(r));
  return p;
}

std::string describeOpenFace(const Performance& p, double minConfidence) {
  char threshold[16];
  std::snprintf(threshold, sizeof threshold, "%.2f", minConfidence);
  const OpenFaceStats& st = p.stats;
  return "openface: " + p.timeline.name + ": " + std::to_string(st.rows) + " frames, " + std::to_string(st.used) + " used, " +
         std::to_string(st.failed) + " with success 0 and " + std::to_string(st.lowConfidence) + " below confidence " +
         threshold + " (the face holds the last good values)" +
         (st.otherFaces ? ", " + std::to_string(st.otherFaces) + " rows of other faces ignored" : "");
}

}  // namespace facsrig::session
