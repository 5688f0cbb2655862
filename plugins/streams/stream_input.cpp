#include "plugins/streams/stream_input.hpp"

#include "runtime/rig_runtime.hpp"
#include "plugins/streams/stream_endpoint.hpp"

namespace facsrig::plugins::streams {

bool StreamInput::open(runtime::RigRuntime& rig, const std::string& option, const std::string& text, OnPacket onPacket,
                       OnTick onTick, std::string* error) {
  auto at = parseStreamEndpoint(option, text, error);
  if (!at) return false;
  std::string why;
  if (!server_.open(*at, &why)) {
    *error = option + " " + text + ": " + why;
    return false;
  }
  sources_ = std::make_unique<StreamSources>(rig, stream_);
  rig.addTickHook([this, onPacket = std::move(onPacket), onTick = std::move(onTick)](core::AuController& c) {
    server_.poll([&](std::string_view packet) { return onPacket(packet, server_.peer(), c); }, kPacketsPerTick);
    if (onTick) onTick(c);
    sources_->releaseSilent(c);
  });
  rig.setStatus(option.substr(2), at->host + ":" + std::to_string(server_.port()));
  return true;
}

std::optional<core::SourceId> StreamInput::heard(const std::string& peer) {
  const auto source = sources_->heard(peer);
  if (!source) bad_.count(peer, "too many senders");
  return source;
}

bool openStreamOutput(runtime::RigRuntime& rig, const std::string& option, const std::string& text, UdpSender& sender,
                      std::function<void(const core::FaceState&)> send, std::string* error) {
  auto to = parseStreamEndpoint(option, text, error);
  if (!to) return false;
  std::string why;
  if (!sender.open(*to, &why)) {
    *error = option + " " + text + ": " + why;
    return false;
  }
  rig.addFrameObserver(std::move(send));
  rig.setStatus(option.substr(2), to->host + ":" + std::to_string(to->port));
  return true;
}

}  // namespace facsrig::plugins::streams
