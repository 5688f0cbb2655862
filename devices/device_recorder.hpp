// --record-devices FILE: what the devices send (plug-in, raw HID reports,
// gamepad controls, unplug), written as a --device-replay file so a take can
// be replayed and attached to a bug report (docs/mappings.md, "Replay files").
#pragma once

#include <cstdio>
#include <memory>
#include <string>

#include "input/device_event.hpp"

namespace facsrig::devices {

class DeviceRecorder {
 public:
  // Creates `path`, refusing an existing file (like --record); null with *error.
  static std::shared_ptr<DeviceRecorder> create(const std::string& path, std::string* error);
  ~DeviceRecorder();
  DeviceRecorder(const DeviceRecorder&) = delete;
  DeviceRecorder& operator=(const DeviceRecorder&) = delete;

  // `time` is simulation seconds; lines are timed from the first poll seen.
  void startAt(double time);
  // One JSON line, flushed, so a killed rig leaves a usable file.
  void write(double time, const input::DeviceEvent& e);
  std::size_t events() const { return events_; }
  const std::string& path() const { return path_; }

 private:
  DeviceRecorder(std::FILE* f, std::string path) : file_(f), path_(std::move(path)) {}
  std::FILE* file_;
  std::string path_;
  double start_ = -1.0;
  std::size_t events_ = 0;
  bool failed_ = false;
};

// The JSON line for one event at `t` seconds (the replay format).
std::string replayLine(double t, const input::DeviceEvent& e);

// A source that hands on another's events and records them.
std::unique_ptr<input::DeviceSource> recordingSource(std::unique_ptr<input::DeviceSource> inner, std::shared_ptr<DeviceRecorder> recorder);

}  // namespace facsrig::devices
