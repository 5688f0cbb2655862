#include "plugins/streams/stream_endpoint.hpp"

#include <algorithm>
#include <cctype>

#include "core/log.hpp"

namespace facsrig {

std::optional<Endpoint> parseStreamEndpoint(const std::string& option, const std::string& text, std::string* error) {
  const bool portOnly = !text.empty() && std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c); });
  std::string why;
  auto e = parseEndpoint(portOnly ? ":" + text : text, &why);
  if (!e) {
    *error = option + " " + text + ": " + why;
    return std::nullopt;
  }
  if (!isLoopback(e->host))
    logWarn(option + " " + text + ": listening beyond this machine; anyone who can reach " + e->host +
            " can drive or read the face");
  return e;
}

}  // namespace facsrig
