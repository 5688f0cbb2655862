// A one-line terminal progress bar for long offline jobs (rendering):
// "[#########.........]  30/60 frames  12.5 fps  ETA 2 s", redrawn in place.
// On a non-terminal it prints nothing until the final summary line.
#pragma once

#include <chrono>
#include <cstdint>
#include <ostream>
#include <string>

namespace facsrig::session {

class ProgressBar {
 public:
  ProgressBar(std::ostream& out, std::uint64_t total, std::string unit, bool interactive);
  // Redraws when at least 0.1 s has passed (and always at the end).
  void update(std::uint64_t done);
  void finish();
  // The line for `done` of the total after `seconds` (no terminal codes), for tests and logs.
  std::string line(std::uint64_t done, double seconds) const;

 private:
  std::ostream& out_;
  std::uint64_t total_;
  std::string unit_;
  bool interactive_;
  std::chrono::steady_clock::time_point start_, lastDraw_;
  std::uint64_t done_ = 0;
  bool finished_ = false;
};

// True when stderr is a terminal.
bool stderrIsTerminal();

}  // namespace facsrig::session
