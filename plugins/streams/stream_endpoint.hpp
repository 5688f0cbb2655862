// The HOST:PORT option of a stream: "PORT", ":PORT", "HOST:PORT" or
// "[v6]:PORT"; loopback unless a host is given, with a warning for an
// address other machines can reach (a stream has no authentication).
#pragma once

#include <optional>
#include <string>

#include "net/udp_server.hpp"

namespace facsrig::plugins::streams {

// `option` names the flag in errors ("--osc 127.0.0.1:x: port must be ...").
std::optional<net::Endpoint> parseStreamEndpoint(const std::string& option, const std::string& text,
                                            std::string* error);

}  // namespace facsrig::plugins::streams
