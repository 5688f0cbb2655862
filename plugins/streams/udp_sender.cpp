#include "plugins/streams/udp_sender.hpp"

#include <netdb.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace facsrig::plugins::streams {

UdpSender::~UdpSender() {
  if (fd_ >= 0) ::close(fd_);
}

bool UdpSender::open(const net::Endpoint& to, std::string* error) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_DGRAM;
  hints.ai_flags = AI_NUMERICSERV;
  addrinfo* res = nullptr;
  const std::string port = std::to_string(to.port);
  if (int rc = getaddrinfo(to.host.c_str(), port.c_str(), &hints, &res); rc != 0) {
    *error = "cannot resolve " + to.host + ": " + gai_strerror(rc);
    return false;
  }
  std::string last = "no address";
  for (addrinfo* ai = res; ai && fd_ < 0; ai = ai->ai_next) {
    int fd = ::socket(ai->ai_family, ai->ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC, ai->ai_protocol);
    if (fd < 0) continue;
    if (::connect(fd, ai->ai_addr, ai->ai_addrlen) != 0) {
      last = std::strerror(errno);
      ::close(fd);
      continue;
    }
    fd_ = fd;
  }
  freeaddrinfo(res);
  if (fd_ < 0) *error = "cannot send to " + to.host + ":" + port + ": " + last;
  return fd_ >= 0;
}

bool UdpSender::send(std::string_view datagram) {
  // ECONNREFUSED (nobody listening yet) and EAGAIN are drops, not errors:
  // a stream output keeps going until the receiver appears.
  if (fd_ >= 0 && ::send(fd_, datagram.data(), datagram.size(), MSG_DONTWAIT) == ssize_t(datagram.size())) {
    ++sent_;
    return true;
  }
  ++dropped_;
  return false;
}

}  // namespace facsrig::plugins::streams
