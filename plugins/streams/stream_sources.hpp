// Who is talking on a stream: each sender is a named source ("osc:" + peer)
// with owner tracking like a device; a sender silent for kSilence releases
// its channels smoothly. The number of senders is bounded. Malformed packets
// are counted and logged rate-limited (BadPackets).
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/au_controller.hpp"
#include "core/log.hpp"

namespace facsrig::runtime {
class RigRuntime;
}

namespace facsrig::plugins::streams {

class StreamSources {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr auto kSilence = std::chrono::seconds(1);
  static constexpr std::size_t kMaxSenders = 64;
  // Distinct sender names one stream registers; a sender that keeps changing
  // its port would otherwise name a new source per packet. Past the bound,
  // new senders share the name "<prefix>:others".
  static constexpr std::size_t kMaxNames = 256;

  // `prefix` is the protocol: "osc", "vmc", "livelink".
  StreamSources(runtime::RigRuntime& rig, std::string prefix) : rig_(rig), prefix_(std::move(prefix)) {}

  // The source for a sender, marked as heard now; nothing when kMaxSenders
  // others are already active (the packet is dropped).
  std::optional<core::SourceId> heard(const std::string& peer, Clock::time_point now = Clock::now());
  // Releases the channels of senders silent for kSilence (call every tick).
  void releaseSilent(core::AuController& c, Clock::time_point now = Clock::now());
  std::size_t active() const { return senders_.size(); }
  std::uint64_t refused() const { return refused_; }

 private:
  struct Sender {
    std::string peer;
    core::SourceId id;
    Clock::time_point last;
  };
  runtime::RigRuntime& rig_;
  std::string prefix_;
  std::string sourceName(const std::string& peer);

  std::vector<Sender> senders_;
  std::set<std::string> named_;  // peers given a name of their own
  std::uint64_t refused_ = 0;
};

// Counts packets refused whole and logs the first few, then every 1000th.
class BadPackets {
 public:
  explicit BadPackets(std::string stream) : stream_(std::move(stream)) {}
  void count(const std::string& peer, const std::string& why);
  std::uint64_t total() const { return log_.count(); }

 private:
  std::string stream_;
  core::LogLimiter log_;
};

}  // namespace facsrig::plugins::streams
