// Plays a recorded stream of device events into the rig, on simulation time
// (so a replay is as repeatable as the tick rate). Format: JSON lines, see
// docs/mappings.md "Replay files". The whole file is checked before anything
// plays; errors name the file, line and field.
#pragma once

#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "input/device_event.hpp"

namespace facsrig::devices {

struct TimedEvent {
  double time;  // seconds after the replay starts
  input::DeviceEvent event;
};

std::variant<std::vector<TimedEvent>, std::string> parseReplay(std::string_view text, const std::string& source);

class ReplaySource : public input::DeviceSource {
 public:
  static std::variant<std::unique_ptr<ReplaySource>, std::string> load(const std::string& path);
  explicit ReplaySource(std::vector<TimedEvent> events, std::string label = "replay")
      : events_(std::move(events)), label_(std::move(label)) {}
  std::string_view name() const override { return "replay"; }
  void poll(double time, std::vector<input::DeviceEvent>& out) override;
  bool finished() const { return next_ >= events_.size(); }

 private:
  std::vector<TimedEvent> events_;
  std::string label_;
  std::size_t next_ = 0;
  double start_ = -1.0;
};

}  // namespace facsrig::devices
