#include "devices/device_recorder.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>

#include "core/log.hpp"

namespace facsrig::devices {

namespace {

std::string hex16(std::uint16_t v) {
  char b[8];
  std::snprintf(b, sizeof b, "%04x", unsigned(v));
  return b;
}

// Replay device names are the file's own; a replayed device keeps its name.
std::string deviceName(const std::string& key) {
  constexpr std::string_view kReplay = "replay:";
  return key.rfind(kReplay, 0) == 0 ? key.substr(kReplay.size()) : key;
}

class RecordingSource : public input::DeviceSource {
 public:
  RecordingSource(std::unique_ptr<input::DeviceSource> inner, std::shared_ptr<DeviceRecorder> rec)
      : inner_(std::move(inner)), rec_(std::move(rec)) {}
  std::string_view name() const override { return inner_->name(); }
  void poll(double time, std::vector<input::DeviceEvent>& out) override {
    rec_->startAt(time);
    const std::size_t first = out.size();
    inner_->poll(time, out);
    for (std::size_t i = first; i < out.size(); ++i) rec_->write(time, out[i]);
  }

 private:
  std::unique_ptr<input::DeviceSource> inner_;
  std::shared_ptr<DeviceRecorder> rec_;
};

}  // namespace

std::string replayLine(double t, const input::DeviceEvent& e) {
  nlohmann::ordered_json j;
  j["t"] = std::round(t * 1e6) / 1e6;
  j["device"] = deviceName(e.device);
  using T = input::DeviceEvent::Type;
  switch (e.type) {
    case T::Added: {
      const input::DeviceInfo& i = e.info;
      nlohmann::ordered_json a;
      a["kind"] = std::string(deviceKindName(i.kind));
      if (!i.name.empty()) a["name"] = i.name;
      if (!i.manufacturer.empty()) a["manufacturer"] = i.manufacturer;
      a["vid"] = hex16(i.vendorId);
      a["pid"] = hex16(i.productId);
      if (!i.serial.empty()) a["serial"] = i.serial;
      if (!i.guid.empty()) a["guid"] = i.guid;
      if (i.usagePage) a["usage_page"] = hex16(i.usagePage);
      if (i.usage) a["usage"] = hex16(i.usage);
      j["add"] = a;
      break;
    }
    case T::Removed: j["remove"] = true; break;
    case T::Control:
      j["control"] = e.control;
      j["value"] = e.value;
      break;
    case T::Report: {
      std::string hex;
      for (std::uint8_t b : e.report) hex += hex16(b).substr(2);
      j["report"] = hex;
      break;
    }
  }
  // Names from devices may hold any bytes; replace, never throw.
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::shared_ptr<DeviceRecorder> DeviceRecorder::create(const std::string& path, std::string* error) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) {
    *error = "--record-devices " + path + ": cannot create file: " + std::strerror(errno) +
             (errno == EEXIST ? " (it is never overwritten; choose another name)" : "");
    return nullptr;
  }
  std::FILE* f = ::fdopen(fd, "w");
  if (!f) {
    *error = "--record-devices " + path + ": " + std::strerror(errno);
    ::close(fd);
    return nullptr;
  }
  std::fputs("# facsrig device recording: replay with --device-replay (docs/mappings.md)\n", f);
  return std::shared_ptr<DeviceRecorder>(new DeviceRecorder(f, path));
}

DeviceRecorder::~DeviceRecorder() {
  if (std::fclose(file_) != 0 && !failed_) core::logWarn("devices: --record-devices " + path_ + ": " + std::strerror(errno));
  core::logInfo("devices: recorded " + std::to_string(events_) + " device events to " + path_);
}

void DeviceRecorder::startAt(double time) {
  if (start_ < 0.0) start_ = time;
}

void DeviceRecorder::write(double time, const input::DeviceEvent& e) {
  startAt(time);
  const std::string line = replayLine(time - start_, e) + "\n";
  if (std::fputs(line.c_str(), file_) < 0 || std::fflush(file_) != 0) {
    if (!failed_) core::logWarn("devices: --record-devices " + path_ + ": write failed: " + std::strerror(errno));
    failed_ = true;
    return;
  }
  ++events_;
}

std::unique_ptr<input::DeviceSource> recordingSource(std::unique_ptr<input::DeviceSource> inner, std::shared_ptr<DeviceRecorder> recorder) {
  return std::make_unique<RecordingSource>(std::move(inner), std::move(recorder));
}

}  // namespace facsrig::devices
