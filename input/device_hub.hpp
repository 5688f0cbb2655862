// Devices meet their mappings: polls every source once per tick, attaches a
// MappingEngine to each device a mapping matches, gives each device its own
// SourceId, named after its device key by the runtime (kept across unplug/replug), releases a device's AUs when it goes
// away and reattaches it when it comes back.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "input/device_event.hpp"
#include "input/mapping.hpp"
#include "input/mapping_engine.hpp"

namespace facsrig::input {

// Ids given to devices when no runtime names them (tests, benchmarks).
inline constexpr core::SourceId kFirstDeviceSource = 100;

struct HubStats {
  std::uint64_t plugged = 0, unplugged = 0, unmatched = 0;
  std::uint64_t strayEvents = 0;  // for devices not attached (no mapping, or before "added")
};

class DeviceHub {
 public:
  DeviceHub(std::vector<Mapping> mappings, int tickHz);

  void addSource(std::unique_ptr<DeviceSource> source);
  // On the simulation thread, before the controller ticks.
  void tick(core::AuController& c);
  // Feeds one event as if a source had produced it (sources, tests, benchmarks).
  void handle(const DeviceEvent& e, core::AuController& c);
  // Releases every attached device (the rig is stopping).
  void releaseAll(core::AuController& c);

  const std::vector<Mapping>& mappings() const { return mappings_; }
  const MappingEngine* engine(const std::string& deviceKey) const;
  std::size_t attachedCount() const { return attached_.size(); }
  // Every attached device with its engine, in key order (displays).
  template <class F>
  void forEachAttached(F&& f) const {
    for (const auto& [_, a] : attached_) f(a.info, *a.engine);
  }
  const HubStats& stats() const { return stats_; }

  // Called when the active bank or mode shown to the user changes ("bank", "mode").
  void setStatusSink(std::function<void(const std::string&, const std::string&)> sink) { status_ = std::move(sink); }
  // Gives each new device its SourceId from its key ("gamepad:...", "hid:...");
  // the live rig passes RigRuntime::registerSource so ids carry names.
  void setSourceNamer(std::function<core::SourceId(const std::string&)> namer) { namer_ = std::move(namer); }

 private:
  struct Attached {
    DeviceInfo info;
    std::unique_ptr<MappingEngine> engine;
  };
  void publishStatus(const Attached* a);

  std::vector<Mapping> mappings_;
  int tickHz_;
  std::vector<std::unique_ptr<DeviceSource>> sources_;
  std::map<std::string, Attached> attached_;
  std::map<std::string, core::SourceId> sourceIds_;  // by device key, stable for the session
  std::vector<DeviceEvent> events_;
  HubStats stats_;
  std::function<void(const std::string&, const std::string&)> status_;
  std::function<core::SourceId(const std::string&)> namer_;
  std::string lastBank_, lastMode_, statusDevice_;
};

}  // namespace facsrig::input
