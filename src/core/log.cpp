#include "core/log.hpp"

#include <atomic>
#include <cstdio>
#include <mutex>

#include "core/parse_error.hpp"

namespace facsrig::core {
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
  // Every line is one line: text from datagrams and files cannot forge
  // another one or drive the terminal.
  const std::string text = printable(message);
  std::lock_guard lock(gMutex);
  if (gSink) {
    gSink(level, text);
    return;
  }
  std::fprintf(stderr, "facsrig: %s: %.*s\n", label(level), int(text.size()), text.data());
}

}  // namespace facsrig::core
