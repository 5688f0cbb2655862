#include "log.hpp"

#include <atomic>
#include <cstdio>
#include <mutex>

namespace facsrig {
namespace {
std::atomic<LogLevel> gLevel{LogLevel::Info};
std::mutex gMutex;
std::function<void(LogLevel, std::string_view)> gSink;

const char* label(LogLevel l) {
  switch (l) {
    case LogLevel::Error: return "error";
    case LogLevel::Warn: return "warn";
    case LogLevel::Info: return "info";
    case LogLevel::Debug: return "debug";
  }
  return "?";
}
}  // namespace

std::optional<LogLevel> logLevelByName(std::string_view n) {
  if (n == "error") return LogLevel::Error;
  if (n == "warn" || n == "warning") return LogLevel::Warn;
  if (n == "info") return LogLevel::Info;
  if (n == "debug") return LogLevel::Debug;
  return std::nullopt;
}

void setLogLevel(LogLevel level) { gLevel = level; }
LogLevel logLevel() { return gLevel; }

void setLogSink(std::function<void(LogLevel, std::string_view)> sink) {
  std::lock_guard lock(gMutex);
  gSink = std::move(sink);
}

void log(LogLevel level, std::string_view message) {
  if (level > gLevel.load()) return;
  std::lock_guard lock(gMutex);
  if (gSink) {
    gSink(level, message);
    return;
  }
  std::fprintf(stderr, "facsrig: %s: %.*s\n", label(level), int(message.size()), message.data());
}

}  // namespace facsrig
