#include "session/recorder.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cstring>
#include <ctime>

#include "core/log.hpp"
#include "session/timeline.hpp"

namespace facsrig::session {

namespace {

std::string shortest(double v) {
  char buf[32];
  auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc{} ? std::string(buf, ptr) : std::to_string(v);
}

std::string_view easingName(core::Easing e) {
  switch (e) {
    case core::Easing::Linear: return "linear";
    case core::Easing::EaseIn: return "ease-in";
    case core::Easing::EaseOut: return "ease-out";
    case core::Easing::EaseInOut: return "ease-in-out";
  }
  return "linear";
}

bool sameTiming(const std::optional<core::TargetRequest::Timing>& a, const std::optional<core::TargetRequest::Timing>& b) {
  if (a.has_value() != b.has_value()) return false;
  return !a || (a->onset == b->onset && a->apex == b->apex && a->offset == b->offset && a->easing == b->easing);
}

}  // namespace

std::unique_ptr<Recorder> Recorder::create(const std::string& path, int tickHz, std::uint64_t startTick,
                                           std::string* error) {
  // O_EXCL: never truncate an earlier recording.
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) {
    if (error)
      *error = path + ": cannot create recording: " + std::strerror(errno) +
               (errno == EEXIST ? " (it is never overwritten; choose another name)" : "");
    return nullptr;
  }
  std::FILE* f = ::fdopen(fd, "w");
  if (!f) {
    ::close(fd);
    if (error) *error = path + ": " + std::strerror(errno);
    return nullptr;
  }
  std::unique_ptr<Recorder> r(new Recorder(f, path, tickHz, startTick));
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  std::string header = std::string(kRecordingMarker) + " v1, tick-hz " + std::to_string(tickHz) + ", started " + stamp +
                       "\n# Every change of AU targets from any source; replay: facsrig play " + path +
                       "\n# source: who set the row (api, a device, a timeline, a stream; informative, ignored on replay)\n"
                       "time,source,speed,onset,apex,offset,easing";
  for (const core::Channel& c : core::channels()) header += "," + c.name;
  header += "\n";
  if (!r->check(std::fputs(header.c_str(), f) >= 0 && std::fflush(f) == 0)) {
    if (error) *error = r->error_;
    return nullptr;
  }
  return r;
}

Recorder::Recorder(std::FILE* f, std::string path, int tickHz, std::uint64_t startTick)
    : file_(f), path_(std::move(path)), tickHz_(tickHz), startTick_(startTick), lastSync_(startTick), lastTick_(startTick) {}

Recorder::~Recorder() {
  if (file_) close(lastTick_);
}

bool Recorder::check(bool ok) {
  if (!ok && error_.empty()) {
    error_ = path_ + ": write failed: " + std::strerror(errno);
    lastReminder_ = lastTick_;
    core::logError("recorder: RECORDING FAILED, changes are no longer recorded: " + error_);
  }
  return ok;
}

bool Recorder::fits(const Row& row, const core::TargetChange& c) const {
  return row.tick == c.tick && row.source == c.source && row.speed == c.speed && sameTiming(row.envelope, c.envelope) &&
         !row.values[c.channel];
}

void Recorder::observe(const core::TargetChange& c) {
  if (!file_ || failed() || c.channel >= core::channelCount()) return;
  lastTick_ = std::max(lastTick_, c.tick);
  if (pending_.empty() || !fits(pending_.back(), c))
    pending_.push_back(Row{c.tick, c.source, c.speed, c.envelope, std::vector<std::optional<double>>(core::channelCount())});
  pending_.back().values[c.channel] = c.target;
}

void Recorder::writeRow(const Row& row) {
  const std::uint64_t t = row.tick >= startTick_ ? row.tick - startTick_ : 0;
  char time[48];
  std::snprintf(time, sizeof time, "%.6f", double(t) / tickHz_);
  std::string line = time;
  line += "," + (names_ ? names_(row.source) : std::to_string(row.source)) + ",";
  if (row.envelope) {
    const auto& e = *row.envelope;
    line += "," + shortest(e.onset) + "," + (e.apex < 0.0 ? std::string() : shortest(e.apex)) + "," + shortest(e.offset) +
            "," + std::string(easingName(e.easing));
  } else {
    line += shortest(row.speed) + ",,,,";
  }
  for (const auto& v : row.values) {
    line += ",";
    if (v) line += shortest(*v);
  }
  line += "\n";
  // One fputs per row: a kill leaves whole rows plus at most one cut line.
  if (check(std::fputs(line.c_str(), file_) >= 0)) ++rows_;
  dirty_ = true;
}

bool Recorder::flush(std::uint64_t controllerTick) {
  if (!file_) return false;
  lastTick_ = std::max(lastTick_, controllerTick);
  if (failed()) {
    pending_.clear();
    if (controllerTick >= lastReminder_ + 5 * std::uint64_t(tickHz_)) {
      lastReminder_ = controllerTick;
      core::logError("recorder: RECORDING FAILED, changes are not being recorded: " + error_);
    }
    return false;
  }
  for (const Row& r : pending_)
    if (!failed()) writeRow(r);
  pending_.clear();
  if (!dirty_) return error_.empty();
  bool ok = check(std::fflush(file_) == 0);
  dirty_ = false;
  if (controllerTick >= lastSync_ + std::uint64_t(tickHz_)) {
    // Survive a power loss too, but at most once a second: fdatasync can stall.
    ok = check(::fdatasync(::fileno(file_)) == 0) && ok;
    lastSync_ = controllerTick;
  }
  return ok;
}

bool Recorder::close(std::uint64_t endTick) {
  if (!file_) return error_.empty();
  if (failed()) {  // keep the valid prefix; an end row after a gap would lie
    pending_.clear();
    std::fclose(file_);
    file_ = nullptr;
    return false;
  }
  for (const Row& r : pending_) writeRow(r);
  pending_.clear();
  // A blank row marks the end, so playback lasts as long as the session did.
  endTick = std::max(endTick, lastTick_);
  const std::uint64_t t = endTick >= startTick_ ? endTick - startTick_ : 0;
  char time[48];
  std::snprintf(time, sizeof time, "%.6f", double(t) / tickHz_);
  std::string line = std::string(time) + ",,,,,,";
  for (std::size_t i = 0; i < core::channelCount(); ++i) line += ",";
  line += "\n";
  check(std::fputs(line.c_str(), file_) >= 0);
  bool ok = check(std::fflush(file_) == 0);
  ok = check(::fdatasync(::fileno(file_)) == 0) && ok;
  ok = check(std::fclose(file_) == 0) && ok;
  file_ = nullptr;
  return ok && error_.empty();
}

}  // namespace facsrig::session
