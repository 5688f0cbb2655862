// A connected, non-blocking UDP socket for stream outputs: send() never
// blocks the simulation thread; a datagram the kernel cannot take is dropped
// and counted.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "net/udp_server.hpp"

namespace facsrig::plugins::streams {

class UdpSender {
 public:
  UdpSender() = default;
  ~UdpSender();
  UdpSender(const UdpSender&) = delete;
  UdpSender& operator=(const UdpSender&) = delete;

  bool open(const net::Endpoint& to, std::string* error);
  bool send(std::string_view datagram);
  std::uint64_t sent() const { return sent_; }
  std::uint64_t dropped() const { return dropped_; }

 private:
  int fd_ = -1;
  std::uint64_t sent_ = 0, dropped_ = 0;
};

}  // namespace facsrig::plugins::streams
