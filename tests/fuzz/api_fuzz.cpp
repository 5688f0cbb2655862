// libFuzzer target for the datagram parser and command handling.
// Invariants checked on every input: no crash or sanitizer report, targets
// stay within 0-5, a reply is valid JSON of at most kMaxReply bytes.
#include <cstdint>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string_view>

#include "core/api.hpp"
#include "core/intensity.hpp"

using namespace facsrig;
using namespace facsrig::core;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static bool quiet = [] {
    setLogSink([](LogLevel, std::string_view) {});
    return true;
  }();
  (void)quiet;
  AuController controller(ControllerConfig{60, 1, 0.1});
  Api api(controller);
  const std::string_view datagram(reinterpret_cast<const char*>(data), size);
  auto reply = api.handle(datagram);
  controller.tick();
  if (reply) {
    if (reply->size() > kMaxReply) std::abort();
    if (!nlohmann::json::accept(*reply)) std::abort();
  }
  for (ChannelId c = 0; c < channelCount(); ++c) {
    const double t = controller.target(c);
    if (!(t >= 0.0 && t <= kMaxIntensity)) std::abort();
  }
  return 0;
}
