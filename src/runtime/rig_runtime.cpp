#include "runtime/rig_runtime.hpp"

#include <chrono>
#include <stdexcept>

#include "core/log.hpp"

namespace facsrig::runtime {

using Clock = std::chrono::steady_clock;

RigRuntime::RigRuntime(RuntimeOptions options, core::RigProfile profile)
    : options_(std::move(options)),
      profile_(std::move(profile)),
      controller_(options_.controller),
      api_(controller_) {
  controller_.setSupported(profile_.supportedChannels());
  if (!options_.idle) {
    controller_.idle().setAllEnabled(false);
    controller_.idle().settle();  // still from the first tick, as offline renders are, not faded out over 0.5 s
  }
  controller_.snapshot(published_);
}

RigRuntime::~RigRuntime() { stop(); }

bool RigRuntime::open(std::string* error) {
  if (!options_.udp) return true;
  if (!server_.open(options_.listen, error)) return false;
  if (net::isLoopback(options_.listen.host))
    core::logInfo("api: listening on udp " + options_.listen.host + ":" + std::to_string(server_.port()) + " (loopback)");
  else
    core::logWarn("api: listening on udp " + options_.listen.host + ":" + std::to_string(server_.port()) +
            " - NOT loopback: any host that can reach this address can drive the face");
  return true;
}

void RigRuntime::start() {
  if (running_) return;
  running_ = true;
  thread_ = std::thread([this] { loop(); });
}

void RigRuntime::stop() {
  running_ = false;
  if (thread_.joinable()) thread_.join();
}

void RigRuntime::post(std::function<void(core::AuController&)> action) {
  std::lock_guard lock(postMutex_);
  posted_.push_back(std::move(action));
}

// Hooks and observers are read by the simulation thread without a lock, so
// they are fixed before it starts.
void RigRuntime::addTickHook(std::function<void(core::AuController&)> hook) {
  if (running_) throw std::logic_error("RigRuntime::addTickHook after start()");
  hooks_.push_back(std::move(hook));
}

void RigRuntime::addFrameObserver(std::function<void(const core::FaceState&)> observer) {
  if (running_) throw std::logic_error("RigRuntime::addFrameObserver after start()");
  frameObservers_.push_back(std::move(observer));
}

core::FaceState RigRuntime::latest() const {
  std::lock_guard lock(stateMutex_);
  return published_;
}

core::FaceState RigRuntime::waitForTickAfter(std::uint64_t tick, int timeoutMs) const {
  std::unique_lock lock(stateMutex_);
  stateCv_.wait_for(lock, std::chrono::milliseconds(timeoutMs), [&] { return published_.tick > tick; });
  return published_;
}

core::ApiStats RigRuntime::apiStats() const {
  std::lock_guard lock(stateMutex_);
  return publishedStats_;
}

void RigRuntime::setStatus(const std::string& key, const std::string& value) {
  std::lock_guard lock(stateMutex_);
  for (auto& [k, v] : status_)
    if (k == key) {
      v = value;
      return;
    }
  status_.emplace_back(key, value);
}

std::vector<std::pair<std::string, std::string>> RigRuntime::status() const {
  std::lock_guard lock(stateMutex_);
  return status_;
}

void RigRuntime::publish() {
  if (!frameObservers_.empty()) controller_.snapshot(frame_);
  {
    std::lock_guard lock(stateMutex_);
    if (frameObservers_.empty()) controller_.snapshot(published_);
    else published_ = frame_;
    publishedStats_ = api_.stats();
  }
  stateCv_.notify_all();
  for (auto& o : frameObservers_) o(frame_);
}

void RigRuntime::loop() {
  const auto period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(1.0 / options_.controller.tickHz));
  // A deferred reply (speech's "say") goes back through the socket to the
  // sender of the datagram being handled.
  const core::Api::LaterRoute later = [this] {
    return [this, to = server_.replyTo()](std::string reply) { server_.sendReply(to, reply); };
  };
  const core::Api::Caller api{core::kApiSource, &later};
  const auto handler = [this, &api](std::string_view d) { return api_.handle(d, api); };
  auto next = Clock::now() + period;
  std::uint64_t lateTicks = 0;
  while (running_) {
    // Serve the API until the next tick is due: the wait is to the absolute
    // deadline (no rounding to milliseconds, no spinning) and the drain stops
    // at it, so a flood of datagrams cannot hold the tick back.
    while (Clock::now() < next) {
      if (options_.udp && server_.isOpen()) {
        if (server_.waitUntil(next)) server_.poll(handler, next);
      } else {
        std::this_thread::sleep_until(next);
      }
    }
    {
      std::vector<std::function<void(core::AuController&)>> actions;
      {
        std::lock_guard lock(postMutex_);
        actions.swap(posted_);
      }
      for (auto& a : actions) a(controller_);
    }
    for (auto& h : hooks_) h(controller_);
    controller_.tick();
    publish();
    next += period;
    // Fell far behind (suspended, debugger): resynchronise rather than race.
    if (Clock::now() - next > std::chrono::milliseconds(250)) {
      next = Clock::now() + period;
      if (++lateTicks <= 3) core::logWarn("engine: tick loop fell behind; resynchronised");
    }
  }
}

}  // namespace facsrig::runtime
