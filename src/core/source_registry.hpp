// Names for the sources that write AU targets ("api", "gamepad:Xbox 360
// Controller#1", "timeline:smile.csv", "osc:127.0.0.1:9000"). Owner tracking
// works on the numeric SourceId; people, logs and recordings see the name.
// A name asked for again gets its old id, so a device that is unplugged and
// plugged back keeps its channels' ownership story. Thread-safe: plug-ins
// register while attaching and devices appear on the simulation thread.
#pragma once

#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "core/au_controller.hpp"

namespace facsrig::core {

class SourceRegistry {
 public:
  // Names are never forgotten (a recording may name them at any time), so
  // their number is bounded: past kMaxSources, new names share one id, "other".
  static constexpr std::size_t kMaxSources = 4096;

  SourceRegistry();  // "api" is kApiSource (0)

  // The id for `name`, registering it on first use. Names are cleaned for
  // CSV and log lines (control characters and commas become '_').
  SourceId registerSource(std::string_view name);
  // The name of `id`, or "source#N" for an id never registered here.
  std::string name(SourceId id) const;
  std::size_t size() const;

 private:
  mutable std::mutex mutex_;
  std::vector<std::string> names_;  // index = SourceId
};

}  // namespace facsrig::core
