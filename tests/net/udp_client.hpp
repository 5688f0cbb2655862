// A small blocking UDP client for tests: real sockets on loopback.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cctype>
#include <optional>
#include <string>

namespace facsrig::test {

class UdpClient {
 public:
  explicit UdpClient(std::uint16_t port) {
    fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
    to_.sin_family = AF_INET;
    to_.sin_port = htons(port);
    to_.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  }
  ~UdpClient() { ::close(fd_); }
  bool send(const std::string& d) const {
    return ::sendto(fd_, d.data(), d.size(), 0, reinterpret_cast<const sockaddr*>(&to_), sizeof to_) == ssize_t(d.size());
  }
  std::optional<std::string> receive(int timeoutMs) const {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, timeoutMs) <= 0) return std::nullopt;
    std::string buf(70000, '\0');
    const ssize_t n = ::recv(fd_, buf.data(), buf.size(), 0);
    if (n < 0) return std::nullopt;
    buf.resize(std::size_t(n));
    return buf;
  }
  // Sends and waits for the reply (retrying a lost datagram a few times).
  std::optional<std::string> request(const std::string& d, int timeoutMs = 2000) const {
    for (int attempt = 0; attempt < 5; ++attempt) {
      send(d);
      if (auto r = receive(timeoutMs)) return r;
    }
    return std::nullopt;
  }
  // Sends a request carrying "id":<id> and returns the reply with that id,
  // skipping stale replies to earlier (retried) requests.
  std::optional<std::string> requestWithId(const std::string& json, long id, int timeoutMs = 2000) const {
    std::string d = json;
    d.insert(d.size() - 1, ",\"id\":" + std::to_string(id));
    const std::string tag = "\"id\":" + std::to_string(id);
    for (int attempt = 0; attempt < 5; ++attempt) {
      send(d);
      while (auto r = receive(timeoutMs)) {
        const auto at = r->find(tag);
        if (at != std::string::npos && (at + tag.size() >= r->size() || !std::isdigit(static_cast<unsigned char>((*r)[at + tag.size()]))))
          return r;
      }
    }
    return std::nullopt;
  }
  void drain() const {
    while (receive(0)) {}
  }

 private:
  int fd_;
  sockaddr_in to_{};
};

}  // namespace facsrig::test
