// The running rig: controller, API and UDP server on a fixed-rate simulation
// thread. Other threads (the window, the main thread) read published
// FaceState snapshots and post actions; they never block the tick loop.
//
// One tick, on the simulation thread: serve UDP until the tick is due, run
// posted actions, run tick hooks (inputs: devices, timelines, streams), tick
// the controller, publish the state, run frame observers (outputs: streams,
// the recorder's flush), so every output sees one consistent face.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/api.hpp"
#include "core/au_controller.hpp"
#include "runtime/device_readings.hpp"
#include "core/rig_profile.hpp"
#include "core/source_registry.hpp"
#include "net/udp_server.hpp"
#include "runtime/window_front_end.hpp"

namespace facsrig::runtime {

struct RuntimeOptions {
  core::ControllerConfig controller;
  net::Endpoint listen;
  bool udp = true;
  bool idle = true;
};

class RigRuntime {
 public:
  RigRuntime(RuntimeOptions options, core::RigProfile profile);
  ~RigRuntime();

  // Binds the API socket; false with a message on failure.
  bool open(std::string* error);
  // Starts and stops the simulation thread.
  void start();
  void stop();
  bool running() const { return running_; }

  // Runs `action` on the simulation thread before the next tick.
  void post(std::function<void(core::AuController&)> action);
  // Called on the simulation thread before every tick (device polling,
  // timelines, stream inputs). Only before start().
  void addTickHook(std::function<void(core::AuController&)> hook);
  // Called on the simulation thread after every tick's state is published
  // (stream outputs, the recorder). Only before start().
  void addFrameObserver(std::function<void(const core::FaceState&)> observer);
  // Shown by the live window, on the main thread (the control panel). Only
  // before start(); the window reads them when it opens.
  void addWindowFrontEnd(std::shared_ptr<WindowFrontEnd> frontEnd) { windowFrontEnds_.push_back(std::move(frontEnd)); }
  const std::vector<std::shared_ptr<WindowFrontEnd>>& windowFrontEnds() const { return windowFrontEnds_; }

  // The SourceId for a named source ("gamepad:...", "osc:...", "timeline:...");
  // the same name gets the same id. Any thread.
  core::SourceId registerSource(std::string_view name) { return sources_.registerSource(name); }
  std::string sourceName(core::SourceId id) const { return sources_.name(id); }
  std::size_t sourceCount() const { return sources_.size(); }
  const core::SourceRegistry& sources() const { return sources_; }

  // The latest published state (copy); blocks only for the copy.
  core::FaceState latest() const;
  // Waits until a tick after `tick` has been published, or timeout.
  core::FaceState waitForTickAfter(std::uint64_t tick, int timeoutMs) const;

  // Short named status lines for displays (the window overlay): "bank", "mode", ...
  void setStatus(const std::string& key, const std::string& value);
  std::vector<std::pair<std::string, std::string>> status() const;
  // Live device controls for displays (published by the devices plug-in).
  DeviceReadingsBoard& deviceReadings() { return deviceReadings_; }

  const core::RigProfile& profile() const { return profile_; }
  std::uint16_t port() const { return server_.port(); }
  core::ApiStats apiStats() const;
  core::Api& api() { return api_; }  // add commands before start()
  // Direct access for setup (observers, supported channels) before start();
  // afterwards use post() or a tick hook, which run on the simulation thread.
  core::AuController& controllerForSetup() { return controller_; }

 private:
  void loop();
  void publish();

  RuntimeOptions options_;
  core::RigProfile profile_;
  core::AuController controller_;
  core::Api api_;
  net::UdpServer server_;
  std::thread thread_;
  std::atomic<bool> running_{false};

  std::mutex postMutex_;
  std::vector<std::function<void(core::AuController&)>> posted_;
  std::vector<std::function<void(core::AuController&)>> hooks_;
  std::vector<std::function<void(const core::FaceState&)>> frameObservers_;
  std::vector<std::shared_ptr<WindowFrontEnd>> windowFrontEnds_;
  core::FaceState frame_;  // the simulation thread's copy of what it published
  core::SourceRegistry sources_;
  DeviceReadingsBoard deviceReadings_;

  mutable std::mutex stateMutex_;
  mutable std::condition_variable stateCv_;
  core::FaceState published_;
  std::vector<std::pair<std::string, std::string>> status_;
  core::ApiStats publishedStats_;
};

}  // namespace facsrig::runtime
