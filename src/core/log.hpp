// Logging with levels and a replaceable sink (stderr by default; tests capture it).
// Control characters in a message are escaped (printable()): one call, one line.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace facsrig::core {

enum class LogLevel : std::uint8_t { Error, Warn, Info, Debug };

std::optional<LogLevel> logLevelByName(std::string_view name);  // "error", "warn", "info", "debug"
void setLogLevel(LogLevel level);
LogLevel logLevel();
void setLogSink(std::function<void(LogLevel, std::string_view)> sink);  // nullptr: stderr
void log(LogLevel level, std::string_view message);

inline void logError(std::string_view m) { log(LogLevel::Error, m); }
inline void logWarn(std::string_view m) { log(LogLevel::Warn, m); }
inline void logInfo(std::string_view m) { log(LogLevel::Info, m); }
inline void logDebug(std::string_view m) { log(LogLevel::Debug, m); }

// Lets the first `burst` events through, then one in every `every`, so a flood
// of bad datagrams cannot flood the log. Deterministic: counts, not clocks.
class LogLimiter {
 public:
  explicit LogLimiter(std::uint64_t burst = 10, std::uint64_t every = 1000) : burst_(burst), every_(every) {}
  // True when this event should be logged; `count` is the running total.
  bool allow() {
    ++count_;
    return count_ <= burst_ || count_ % every_ == 0;
  }
  std::uint64_t count() const { return count_; }

 private:
  std::uint64_t burst_, every_, count_ = 0;
};

}  // namespace facsrig::core
