#include "session/progress_bar.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace facsrig::session {

using Clock = std::chrono::steady_clock;

bool stderrIsTerminal() { return ::isatty(STDERR_FILENO) == 1; }

ProgressBar::ProgressBar(std::ostream& out, std::uint64_t total, std::string unit, bool interactive)
    : out_(out), total_(total), unit_(std::move(unit)), interactive_(interactive), start_(Clock::now()),
      lastDraw_(start_ - std::chrono::seconds(1)) {}

std::string ProgressBar::line(std::uint64_t done, double seconds) const {
  constexpr int kWidth = 30;
  const double f = total_ ? std::min(1.0, double(done) / double(total_)) : 1.0;
  const int filled = int(std::lround(f * kWidth));
  std::string bar = "[" + std::string(std::size_t(filled), '#') + std::string(std::size_t(kWidth - filled), '.') + "]";
  char buf[160];
  const double rate = seconds > 0.0 ? double(done) / seconds : 0.0;
  if (done < total_ && rate > 0.0)
    std::snprintf(buf, sizeof buf, " %3d%% %llu/%llu %s  %.1f %s/s  ETA %.0f s", int(f * 100.0), (unsigned long long)done,
                  (unsigned long long)total_, unit_.c_str(), rate, unit_.c_str(), double(total_ - done) / rate);
  else
    std::snprintf(buf, sizeof buf, " %3d%% %llu/%llu %s  %.1f %s/s  %.1f s", int(f * 100.0), (unsigned long long)done,
                  (unsigned long long)total_, unit_.c_str(), rate, unit_.c_str(), seconds);
  return bar + buf;
}

void ProgressBar::update(std::uint64_t done) {
  done_ = done;
  const auto now = Clock::now();
  if (!interactive_ || (now - lastDraw_ < std::chrono::milliseconds(100) && done < total_)) return;
  lastDraw_ = now;
  out_ << "\r" << line(done, std::chrono::duration<double>(now - start_).count()) << "\x1b[K" << std::flush;
}

void ProgressBar::finish() {
  if (finished_) return;
  finished_ = true;
  const double s = std::chrono::duration<double>(Clock::now() - start_).count();
  out_ << (interactive_ ? "\r" : "") << line(done_, s) << (interactive_ ? "\x1b[K\n" : "\n") << std::flush;
}

}  // namespace facsrig::session
