// Runs the facsrig binary as a user would, for CLI tests.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace facsrig::test {

struct Result {
  int status;
  std::string output;
};

// Runs the shell command `cmd` and returns its exit status and combined
// stdout/stderr (-1 if it did not exit, or could not be started).
inline Result runCommand(const std::string& cmd) {
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return {-1, "cannot start: " + cmd};
  std::string out;
  std::array<char, 4096> buf{};
  while (std::size_t n = fread(buf.data(), 1, buf.size(), p)) out.append(buf.data(), n);
  const int st = pclose(p);
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, out};
}

// Runs `FACSRIG_BINARY args` (after an optional "VAR=value " environment
// prefix) and returns its exit status and combined stdout/stderr.
inline Result runFacsrig(const std::string& args, const std::string& envPrefix = "") {
  return runCommand(envPrefix + std::string(FACSRIG_BINARY) + " " + args);
}

}  // namespace facsrig::test
