// The recorder: writes every change of AU targets, from any source (UDP API,
// gamepad, HID, timeline replay), as a CSV timeline that `facsrig play`
// reproduces tick for tick.
//
// Registered as an AuController observer; all calls come from the simulation
// thread. Changes are grouped into rows (same tick, source, speed, envelope;
// a channel at most once per row, so order is kept) and written at the next
// flush(). The runtime flushes before every API reply and every tick, so a
// change is in the kernel (survives kill -9) before it is acknowledged;
// fdatasync runs at most once a second of ticks (and at close), so a power
// loss loses at most the last second. The file starts with kRecordingMarker
// so a reader treats an unterminated last line as a cut row.
//
// A failed write (full disk, file-size limit) is sticky and loud: nothing
// more is written (the file stays a valid prefix), state() says "failed: ..."
// for replies and the window, and the log repeats it every 5 seconds.
#pragma once

#include <cstdint>
#include <cstdio>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/au_controller.hpp"

namespace facsrig::session {

class Recorder {
 public:
  // Creates `path` (refusing to overwrite an existing file: recordings are
  // never lost by a repeated command). Times are ticks since `startTick`.
  static std::unique_ptr<Recorder> create(const std::string& path, int tickHz, std::uint64_t startTick,
                                          std::string* error);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // Names the source column ("api", "sdl:...", "timeline:x.csv"); without
  // it the column holds the numeric SourceId.
  void setSourceNames(std::function<std::string(core::SourceId)> names) { names_ = std::move(names); }
  void observe(const core::TargetChange& change);
  // Writes pending rows; `controllerTick` paces the once-a-second fdatasync.
  bool flush(std::uint64_t controllerTick);
  // Writes pending rows and a blank end row at `endTick` (the session's length;
  // never before the last change), then closes. The destructor closes at the last tick seen.
  bool close(std::uint64_t endTick);

  std::uint64_t rowsWritten() const { return rows_; }
  const std::string& path() const { return path_; }
  const std::string& error() const { return error_; }  // the first write error, if any
  bool failed() const { return !error_.empty(); }
  // "ok", or "failed: path: write failed: No space left on device".
  std::string state() const { return failed() ? "failed: " + error_ : "ok"; }

 private:
  Recorder(std::FILE* f, std::string path, int tickHz, std::uint64_t startTick);
  struct Row {
    std::uint64_t tick;
    core::SourceId source;
    double speed;
    std::optional<core::TargetRequest::Timing> envelope;
    std::vector<std::optional<double>> values;  // per channel
  };
  bool fits(const Row& row, const core::TargetChange& c) const;
  void writeRow(const Row& row);
  bool check(bool ok);

  std::FILE* file_;
  std::string path_;
  int tickHz_;
  std::uint64_t startTick_, lastSync_, lastTick_, lastReminder_ = 0;
  std::vector<Row> pending_;
  std::uint64_t rows_ = 0;
  bool dirty_ = false;
  std::string error_;
  std::function<std::string(core::SourceId)> names_;
};

}  // namespace facsrig::session
