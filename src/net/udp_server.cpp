#include "net/udp_server.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>

namespace facsrig::net {

std::optional<Endpoint> parseEndpoint(std::string_view text, std::string* error) {
  Endpoint e;
  std::string_view host, port;
  if (!text.empty() && text.front() == '[') {
    auto close = text.find(']');
    if (close == std::string_view::npos || close + 1 >= text.size() || text[close + 1] != ':') {
      if (error) *error = "expected [IPv6]:PORT";
      return std::nullopt;
    }
    host = text.substr(1, close - 1);
    port = text.substr(close + 2);
  } else {
    auto colon = text.rfind(':');
    if (colon == std::string_view::npos) {
      if (error) *error = "expected HOST:PORT (e.g. 127.0.0.1:5000)";
      return std::nullopt;
    }
    host = text.substr(0, colon);
    port = text.substr(colon + 1);
  }
  unsigned value = 0;
  auto [ptr, ec] = std::from_chars(port.data(), port.data() + port.size(), value);
  if (port.empty() || ec != std::errc{} || ptr != port.data() + port.size() || value > 65535) {
    if (error) *error = "port must be a number 0-65535, got \"" + std::string(port) + "\"";
    return std::nullopt;
  }
  e.host = host.empty() ? "127.0.0.1" : std::string(host);
  e.port = std::uint16_t(value);
  return e;
}

namespace {

bool loopback4(const in_addr& a) { return (ntohl(a.s_addr) >> 24) == 127; }

bool loopback6(const in6_addr& a) {
  if (IN6_IS_ADDR_LOOPBACK(&a)) return true;
  if (!IN6_IS_ADDR_V4MAPPED(&a)) return false;
  in_addr v4{};
  std::memcpy(&v4, &a.s6_addr[12], 4);
  return loopback4(v4);
}

bool loopbackSource(const sockaddr_storage& from) {
  if (from.ss_family == AF_INET) return loopback4(reinterpret_cast<const sockaddr_in*>(&from)->sin_addr);
  if (from.ss_family == AF_INET6) return loopback6(reinterpret_cast<const sockaddr_in6*>(&from)->sin6_addr);
  return false;
}

// Sent instead of a reply that would amplify an off-host request.
constexpr std::string_view kWithheld = R"({"ok":false,"error":"reply withheld: larger than 3x the request; pad it"})";

}  // namespace

bool isLoopback(const std::string& host) {
  if (host == "localhost") return true;
  in_addr a{};
  if (inet_pton(AF_INET, host.c_str(), &a) == 1) return loopback4(a);
  in6_addr a6{};
  if (inet_pton(AF_INET6, host.c_str(), &a6) == 1) return loopback6(a6);
  return false;
}

std::optional<std::string_view> limitReply(std::string_view reply, std::size_t requestSize, bool fromThisHost) {
  if (fromThisHost || reply.size() <= kReplyAmplification * requestSize) return reply;
  if (kWithheld.size() <= kReplyAmplification * requestSize) return kWithheld;
  return std::nullopt;
}

timespec timeoutFor(std::chrono::nanoseconds remaining) {
  if (remaining.count() <= 0) return timespec{0, 0};
  return timespec{time_t(remaining.count() / 1'000'000'000), long(remaining.count() % 1'000'000'000)};
}

UdpServer::~UdpServer() { close(); }

void UdpServer::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

bool UdpServer::open(const Endpoint& at, std::string* error) {
  close();
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_DGRAM;
  hints.ai_flags = AI_PASSIVE | AI_NUMERICSERV;
  addrinfo* res = nullptr;
  const std::string port = std::to_string(at.port);
  if (int rc = getaddrinfo(at.host.c_str(), port.c_str(), &hints, &res); rc != 0) {
    if (error) *error = "cannot resolve " + at.host + ": " + gai_strerror(rc);
    return false;
  }
  std::string lastError = "no address";
  for (addrinfo* ai = res; ai; ai = ai->ai_next) {
    int fd = ::socket(ai->ai_family, ai->ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC, ai->ai_protocol);
    if (fd < 0) { lastError = std::strerror(errno); continue; }
    // A large receive buffer so a burst is queued rather than dropped.
    int rcvbuf = 8 << 20;
    setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &rcvbuf, sizeof rcvbuf);
    if (::bind(fd, ai->ai_addr, ai->ai_addrlen) != 0) {
      lastError = std::strerror(errno);
      ::close(fd);
      continue;
    }
    sockaddr_storage bound{};
    socklen_t len = sizeof bound;
    getsockname(fd, reinterpret_cast<sockaddr*>(&bound), &len);
    port_ = bound.ss_family == AF_INET6 ? ntohs(reinterpret_cast<sockaddr_in6*>(&bound)->sin6_port)
                                        : ntohs(reinterpret_cast<sockaddr_in*>(&bound)->sin_port);
    fd_ = fd;
    break;
  }
  freeaddrinfo(res);
  if (fd_ < 0 && error) *error = "cannot bind " + at.host + ":" + port + ": " + lastError;
  buffer_.resize(65536 + 1);
  return fd_ >= 0;
}

std::size_t UdpServer::poll(const Handler& handler, std::size_t budget) {
  return poll(handler, Clock::time_point::max(), budget);
}

std::size_t UdpServer::poll(const Handler& handler, Clock::time_point deadline, std::size_t budget) {
  std::size_t handled = 0;
  while (fd_ >= 0 && handled < budget && (handled == 0 || Clock::now() < deadline)) {
    sockaddr_storage& from = from_;  // kept for peer(): the current datagram's sender
    from = {};
    socklen_t fromLen = sizeof from;
    // One byte more than the API accepts, so oversize datagrams are detected
    // (MSG_TRUNC returns the real length).
    const ssize_t n = ::recvfrom(fd_, buffer_.data(), buffer_.size(), MSG_TRUNC,
                                 reinterpret_cast<sockaddr*>(&from), &fromLen);
    if (n < 0) {
      if (errno == EINTR) continue;
      break;  // EAGAIN: nothing more waiting
    }
    ++handled;
    ++received_;
    // MSG_TRUNC reports the real length: a datagram larger than the buffer is
    // passed as a full buffer (one byte over the API's limit) so it is refused.
    if (std::size_t(n) > buffer_.size()) ++truncated_;
    const std::size_t len = std::min<std::size_t>(std::size_t(n), buffer_.size());
    fromLen_ = fromLen;
    requestSize_ = len;
    std::optional<std::string> reply = handler(std::string_view(buffer_.data(), len));
    if (reply) sendReply(replyTo(), *reply);
  }
  return handled;
}

void UdpServer::sendReply(const ReplyTo& to, std::string_view reply) {
  if (fd_ < 0 || to.len == 0) return;
  const auto out = limitReply(reply, to.requestSize, loopbackSource(to.addr));
  if (!out || out->size() != reply.size()) ++withheld_;
  if (!out) return;
  if (::sendto(fd_, out->data(), out->size(), MSG_DONTWAIT, reinterpret_cast<const sockaddr*>(&to.addr), to.len) < 0)
    ++replyDrops_;
}

std::string UdpServer::peer() const {
  char host[INET6_ADDRSTRLEN] = "?";
  if (from_.ss_family == AF_INET6) {
    const auto* a = reinterpret_cast<const sockaddr_in6*>(&from_);
    inet_ntop(AF_INET6, &a->sin6_addr, host, sizeof host);
    return "[" + std::string(host) + "]:" + std::to_string(ntohs(a->sin6_port));
  }
  const auto* a = reinterpret_cast<const sockaddr_in*>(&from_);
  inet_ntop(AF_INET, &a->sin_addr, host, sizeof host);
  return std::string(host) + ":" + std::to_string(ntohs(a->sin_port));
}

bool UdpServer::waitUntil(Clock::time_point deadline) const {
  if (fd_ < 0) return false;
  pollfd p{fd_, POLLIN, 0};
  const timespec ts = timeoutFor(std::chrono::duration_cast<std::chrono::nanoseconds>(deadline - Clock::now()));
  return ::ppoll(&p, 1, &ts, nullptr) > 0;
}

bool UdpServer::wait(int timeoutMs) const {
  if (fd_ < 0) return false;
  pollfd p{fd_, POLLIN, 0};
  return ::poll(&p, 1, timeoutMs) > 0;
}

}  // namespace facsrig::net
