// The two halves every stream plug-in (osc, vmc, livelink) shares, so each
// plug-in is only its decode and encode steps.
//
// StreamInput: the UDP endpoint of a `--NAME HOST:PORT` option, the senders as
// named sources ("vmc:127.0.0.1:39539"), refused packets counted and logged
// rate-limited, and a tick hook that takes at most kPacketsPerTick packets,
// then lets the plug-in finish the tick (apply the newest frame), then
// releases the channels of senders that fell silent.
//
// openStreamOutput: the UDP sender of a `--NAME-out HOST:PORT` option and a
// frame observer that encodes each published face.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "plugins/streams/stream_sources.hpp"
#include "plugins/streams/udp_sender.hpp"
#include "net/udp_server.hpp"

namespace facsrig::runtime {
class RigRuntime;
}

namespace facsrig::plugins::streams {

class StreamInput {
 public:
  static constexpr std::size_t kPacketsPerTick = 256;  // bounded work per tick; the rest waits in the socket

  // One packet from `peer`, on the simulation thread; returns the datagram
  // to send back to the peer, if any (OSC's /facsrig/get).
  using OnPacket =
      std::function<std::optional<std::string>(std::string_view packet, const std::string& peer, core::AuController& c)>;
  // After the tick's packets: apply what they left (may be empty).
  using OnTick = std::function<void(core::AuController& c)>;

  // `stream` names the sources ("osc" -> "osc:HOST:PORT") and the log lines;
  // the status line is the option's name without "--".
  explicit StreamInput(std::string stream) : stream_(stream), bad_(std::move(stream)) {}

  // Opens `--option text` and adds the tick hook (before the rig starts).
  bool open(runtime::RigRuntime& rig, const std::string& option, const std::string& text, OnPacket onPacket, OnTick onTick,
            std::string* error);

  // The source of a sender that passed decoding; nothing (and the packet is
  // counted as refused) when too many others are sending.
  std::optional<core::SourceId> heard(const std::string& peer);
  void refuse(const std::string& peer, const std::string& why) { bad_.count(peer, why); }
  std::uint64_t refused() const { return bad_.total(); }
  bool opened() const { return sources_ != nullptr; }

 private:
  std::string stream_;
  net::UdpServer server_;
  std::unique_ptr<StreamSources> sources_;
  BadPackets bad_;
};

// Opens `--option text` into `sender` and adds a frame observer calling
// `send` with each published face (before the rig starts).
bool openStreamOutput(runtime::RigRuntime& rig, const std::string& option, const std::string& text, UdpSender& sender,
                      std::function<void(const core::FaceState&)> send, std::string* error);

}  // namespace facsrig::plugins::streams
