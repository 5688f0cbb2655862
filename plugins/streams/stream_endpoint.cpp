#include "plugins/streams/stream_endpoint.hpp"

#include <algorithm>
#include <cctype>

#include "core/log.hpp"

namespace facsrig::plugins::streams {

std::optional<net::Endpoint> parseStreamEndpoint(const std::string& option, const std::string& text, std::string* error) {
  const bool portOnly = !text.empty() && std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c); });
  std::string why;
  auto e = net::parseEndpoint(portOnly ? ":" + text : text, &why);
  if (!e) {
    *error = option + " " + text + ": " + why;
    return std::nullopt;
  }
  if (!net::isLoopback(e->host))
    core::logWarn(option + " " + text + ": listening beyond this machine; anyone who can reach " + e->host +
            " can drive or read the face");
  return e;
}

}  // namespace facsrig::plugins::streams
