#include "runtime/rig_session.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <ctime>
#include <iostream>

#include "core/log.hpp"
#include "runtime/stop_signals.hpp"

namespace facsrig::runtime {

RigSession::RigSession(std::string who, std::vector<std::unique_ptr<Plugin>> plugins)
    : who_(std::move(who)), plugins_(std::move(plugins)) {}

RigSession::~RigSession() {
  if (rig_) rig_->stop();
  if (attached_)
    for (auto& p : plugins_) p->detach();
}

void RigSession::addOptions(CLI::App& app) {
  engine_.add(app);
  app.add_option("--listen", listen_, "UDP address for the JSON API (HOST:PORT); non-loopback is logged")
      ->capture_default_str();
  app.add_flag("--no-idle", noIdle_, "Start with idle motion (blinks, mouth, eyelids, neck) off");
  app.add_option("--duration", duration_, "Stop after this many seconds (0: run until interrupted)")
      ->check(CLI::NonNegativeNumber);
  for (auto& p : plugins_) p->addOptions(app);
}

const sigset_t& RigSession::stopSignals() {
  static const sigset_t set = blockStopSignals();
  return set;
}

std::optional<int> RigSession::build() {
  if (!engine_.applyLogLevel()) return 2;
  std::string error;
  auto endpoint = net::parseEndpoint(listen_, &error);
  if (!endpoint) {
    std::cerr << who_ << ": --listen " << listen_ << ": " << error << "\n";
    return 2;
  }
  auto profile = loadProfile(engine_.profile);
  if (auto* err = std::get_if<std::string>(&profile)) {
    std::cerr << who_ << ": " << *err << "\n";
    return 1;
  }
  RuntimeOptions o;
  o.controller.tickHz = engine_.tickHz;
  o.controller.seed = engine_.seedOrRandom();
  o.controller.defaultSpeed = engine_.defaultSpeed;
  o.listen = *endpoint;
  o.idle = !noIdle_;
  // Blocked before any thread starts, so only sigwait on the main thread sees
  // them and the simulation thread is never interrupted.
  pthread_sigmask(SIG_BLOCK, &stopSignals(), nullptr);
  rig_ = std::make_unique<RigRuntime>(o, std::move(std::get<core::RigProfile>(profile)));
  return std::nullopt;
}

std::optional<int> RigSession::open() {
  std::string error;
  if (!rig_->open(&error)) {
    std::cerr << who_ << ": " << error << "\n";
    return 1;
  }
  attached_ = true;
  for (auto& p : plugins_)
    if (!p->attach(*rig_, &error)) {
      std::cerr << who_ << ": " << error << "\n";
      return 1;
    }
  const core::ControllerConfig& c = rig_->controllerForSetup().config();
  core::logInfo("engine: " + std::to_string(c.tickHz) + " Hz, seed " + std::to_string(c.seed) + ", profile " +
          rig_->profile().source() + (noIdle_ ? ", idle motion off" : ""));
  return std::nullopt;
}

namespace {

// Waits in short slices so `done` and the duration are noticed promptly.
bool waitForStop(double duration, const std::function<bool()>& done) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  for (;;) {
    timespec slice{0, 50'000'000};
    if (sigtimedwait(&RigSession::stopSignals(), nullptr, &slice) > 0) return true;
    if (done && done()) return false;
    if (duration > 0.0 && std::chrono::duration<double>(Clock::now() - start).count() >= duration) return false;
  }
}

}  // namespace

bool RigSession::run(const FrontEnd& frontEnd, const std::function<bool()>& done) {
  rig_->start();
  bool interrupted = false;
  bool windowed = false;
  if (frontEnd) {
    std::string error;
    windowed = frontEnd(*rig_, stopSignals(), &error);
    if (!windowed) core::logWarn(error + "; running headless");
  }
  if (!windowed) {
    core::logInfo("running headless; Ctrl-C stops");
    interrupted = waitForStop(duration_, done);
  }
  rig_->stop();
  for (auto& p : plugins_) {
    p->detach();
    exitStatus_ = std::max(exitStatus_, p->exitStatus());
  }
  attached_ = false;
  const core::ApiStats st = rig_->apiStats();
  core::logInfo("stopped after " + std::to_string(rig_->latest().tick) + " ticks; datagrams " + std::to_string(st.datagrams) +
          " (OpenFACS applied " + std::to_string(st.legacyApplied) + ", rejected " + std::to_string(st.legacyRejected) +
          "; commands ok " + std::to_string(st.commandsOk) + ", failed " + std::to_string(st.commandsFailed) + ")");
  return interrupted;
}

}  // namespace facsrig::runtime
