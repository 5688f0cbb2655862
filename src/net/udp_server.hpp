// A non-blocking UDP endpoint for the JSON API. poll() drains what has
// arrived, within a budget, and is called from the simulation loop between
// ticks: receiving never blocks the loop and the core stays single-threaded.
#pragma once

#include <cstdint>
#include <functional>
#include <netinet/in.h>
#include <sys/socket.h>
#include <optional>
#include <string>
#include <string_view>

namespace facsrig {

struct Endpoint {
  std::string host = "127.0.0.1";
  std::uint16_t port = 5000;
};

// Parses "HOST:PORT", "[v6]:PORT" or ":PORT"; error text on failure.
std::optional<Endpoint> parseEndpoint(std::string_view text, std::string* error);
bool isLoopback(const std::string& host);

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

  // Handles up to `budget` waiting datagrams; returns how many.
  std::size_t poll(const Handler& handler, std::size_t budget = 4096);
  // Waits up to timeoutMs for a datagram to arrive (for idle loops).
  bool wait(int timeoutMs) const;

  // "HOST:PORT" of the datagram being handled (inside the handler), so
  // streams can name their sources by sender ("osc:127.0.0.1:9000").
  std::string peer() const;

  std::uint64_t received() const { return received_; }
  std::uint64_t truncated() const { return truncated_; }
  std::uint64_t replyDrops() const { return replyDrops_; }

 private:
  int fd_ = -1;
  std::uint16_t port_ = 0;
  std::uint64_t received_ = 0, truncated_ = 0, replyDrops_ = 0;
  std::string buffer_;
  sockaddr_storage from_{};
};

}  // namespace facsrig
