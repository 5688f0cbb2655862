// A non-blocking UDP endpoint for the JSON API. poll() drains what has
// arrived until a deadline (the next tick), and is called from the simulation
// loop between ticks: receiving never blocks the loop, a flood cannot hold a
// tick back by more than one datagram's work, and the core stays single-threaded.
//
// Replies to a source that is not on this host are at most
// kReplyAmplification times the size of its request (a spoofed source address
// cannot turn the rig into an amplifier); a client off-host that wants a large
// reply pads its request (docs/api.md).
#pragma once

#include <time.h>

#include <chrono>
#include <cstdint>
#include <functional>
#include <netinet/in.h>
#include <sys/socket.h>
#include <optional>
#include <string>
#include <string_view>

namespace facsrig::net {

struct Endpoint {
  std::string host = "127.0.0.1";
  std::uint16_t port = 5000;
};

// Parses "HOST:PORT", "[v6]:PORT" or ":PORT"; error text on failure.
std::optional<Endpoint> parseEndpoint(std::string_view text, std::string* error);
// 127.0.0.0/8, ::1, ::ffff:127.x.x.x (IPv4-mapped) and "localhost".
bool isLoopback(const std::string& host);

inline constexpr std::size_t kReplyAmplification = 3;
// What may go back for a request of `requestSize` bytes: `reply` itself from
// this host or when small enough, a short notice when that fits, else nothing.
std::optional<std::string_view> limitReply(std::string_view reply, std::size_t requestSize, bool fromThisHost);

// The poll timeout that reaches `remaining` without waking early: rounded up
// to the nanosecond clock, never down to 0 (which would spin).
timespec timeoutFor(std::chrono::nanoseconds remaining);

class UdpServer {
 public:
  // Called for every datagram; a returned string is sent back to the sender.
  using Handler = std::function<std::optional<std::string>(std::string_view datagram)>;

  UdpServer() = default;
  ~UdpServer();
  UdpServer(const UdpServer&) = delete;
  UdpServer& operator=(const UdpServer&) = delete;

  // Binds; false with a message on failure. Port 0 picks a free port.
  bool open(const Endpoint& at, std::string* error);
  void close();
  bool isOpen() const { return fd_ >= 0; }
  std::uint16_t port() const { return port_; }

  using Clock = std::chrono::steady_clock;
  // Handles up to `budget` waiting datagrams; returns how many.
  std::size_t poll(const Handler& handler, std::size_t budget = 4096);
  // Handles waiting datagrams until `deadline` (checked after each one).
  std::size_t poll(const Handler& handler, Clock::time_point deadline, std::size_t budget = 65536);
  // Waits up to timeoutMs for a datagram to arrive (for idle loops).
  bool wait(int timeoutMs) const;
  // Waits until a datagram arrives or `deadline` passes (to the nanosecond: no spinning).
  bool waitUntil(Clock::time_point deadline) const;

  // "HOST:PORT" of the datagram being handled (inside the handler), so
  // streams can name their sources by sender ("osc:127.0.0.1:9000").
  std::string peer() const;

  // Where the datagram being handled came from (inside the handler), to
  // answer it later: a deferred reply (speech answers after synthesis).
  struct ReplyTo {
    sockaddr_storage addr{};
    socklen_t len = 0;
    std::size_t requestSize = 0;
  };
  ReplyTo replyTo() const { return {from_, fromLen_, requestSize_}; }
  // Sends a deferred reply under the same size limit as an immediate one.
  void sendReply(const ReplyTo& to, std::string_view reply);

  std::uint64_t received() const { return received_; }
  std::uint64_t truncated() const { return truncated_; }
  std::uint64_t replyDrops() const { return replyDrops_; }
  std::uint64_t repliesWithheld() const { return withheld_; }  // too large for an off-host request

 private:
  int fd_ = -1;
  std::uint16_t port_ = 0;
  std::uint64_t received_ = 0, truncated_ = 0, replyDrops_ = 0, withheld_ = 0;
  std::string buffer_;
  sockaddr_storage from_{};
  socklen_t fromLen_ = 0;
  std::size_t requestSize_ = 0;
};

}  // namespace facsrig::net
