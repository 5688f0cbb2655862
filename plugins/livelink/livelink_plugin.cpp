#include "livelink_plugin.hpp"

#include <cmath>

#include "arkit_input.hpp"
#include "head_pose.hpp"
#include "livelink_packet.hpp"
#include "rig_runtime.hpp"
#include "stream_endpoint.hpp"
#include "stream_sources.hpp"
#include "udp_sender.hpp"

namespace facsrig {
namespace {

constexpr std::size_t kPacketsPerTick = 256;  // bounded work per tick; one solve per tick
constexpr double kDegreesPerRadian = 180.0 / M_PI;

class LiveLinkPlugin : public Plugin {
 public:
  void addOptions(CLI::App& app) override {
    app.add_option("--livelink", in_, "Take Live Link Face packets (iPhone) on HOST:PORT (the app sends to port 11111)")
        ->type_name("HOST:PORT");
    app.add_option("--livelink-out", out_, "Send the face as Live Link Face packets (subject \"facsrig\") to HOST:PORT")
        ->type_name("HOST:PORT");
  }

  bool attach(RigRuntime& rig, std::string* error) override {
    if (in_.empty() && out_.empty()) return true;
    if (!arkit_.load(error)) return false;
    // Packet index -> profile target (shapes the profile does not use stay unmapped).
    for (std::size_t k = 0; k < kLiveLinkShapes; ++k) targetOf_[k] = arkit_.target(liveLinkNames()[k]);
    weights_.assign(arkit_.targetCount(), 0.0);
    if (!in_.empty() && !attachInput(rig, error)) return false;
    if (!out_.empty() && !attachOutput(rig, error)) return false;
    return true;
  }

  void detach() override {
    if (!in_.empty())
      logInfo("livelink: " + std::to_string(frames_) + " frames, " + std::to_string(bad_.total()) + " refused");
    if (!out_.empty())
      logInfo("livelink-out: " + std::to_string(sender_.sent()) + " packets sent, " + std::to_string(sender_.dropped()) + " dropped");
  }

 private:
  bool attachInput(RigRuntime& rig, std::string* error) {
    auto at = parseStreamEndpoint("--livelink", in_, error);
    if (!at) return false;
    std::string why;
    if (!server_.open(*at, &why)) {
      *error = "--livelink " + in_ + ": " + why;
      return false;
    }
    sources_ = std::make_unique<StreamSources>(rig, "livelink");
    rig.addTickHook([this](AuController& c) {
      server_.poll([&](std::string_view packet) { return onPacket(packet); }, kPacketsPerTick);
      if (latestSource_) applyLatest(c);
      sources_->releaseSilent(c);
    });
    rig.setStatus("livelink", at->host + ":" + std::to_string(server_.port()));
    return true;
  }

  std::optional<std::string> onPacket(std::string_view packet) {
    const std::string peer = server_.peer();
    std::string why;
    if (!parseLiveLink(packet, frame_, &why)) {
      bad_.count(peer, why);
      return std::nullopt;
    }
    const auto source = sources_->heard(peer);
    if (!source) {
      bad_.count(peer, "too many senders");
      return std::nullopt;
    }
    latest_ = frame_;  // only the newest frame of a tick is solved
    latestSource_ = source;
    ++frames_;
    return std::nullopt;
  }

  void applyLatest(AuController& c) {
    std::fill(weights_.begin(), weights_.end(), 0.0);
    for (std::size_t k = 0; k < kLiveLinkShapes; ++k)
      if (targetOf_[k]) weights_[*targetOf_[k]] = latest_.values[k];
    const HeadAngles head{latest_.values[kLiveLinkHeadYaw] * kDegreesPerRadian,
                          latest_.values[kLiveLinkHeadPitch] * kDegreesPerRadian,
                          latest_.values[kLiveLinkHeadRoll] * kDegreesPerRadian};
    std::vector<AuValue> extra;
    for (const AuValue& v : headAus(head))
      if (c.supported(v.channel)) extra.push_back(v);
    c.apply(arkit_.request(weights_, extra, *latestSource_, c));
    latestSource_.reset();
  }

  bool attachOutput(RigRuntime& rig, std::string* error) {
    auto to = parseStreamEndpoint("--livelink-out", out_, error);
    if (!to) return false;
    std::string why;
    if (!sender_.open(*to, &why)) {
      *error = "--livelink-out " + out_ + ": " + why;
      return false;
    }
    out_frame_.deviceId = "facsrig";
    out_frame_.subject = "facsrig";
    out_frame_.fps = rig.controllerForSetup().config().tickHz;
    rig.addFrameObserver([this](const FaceState& f) { sendFace(f); });
    rig.setStatus("livelink-out", to->host + ":" + std::to_string(to->port));
    return true;
  }

  void sendFace(const FaceState& f) {
    arkit_.profile().evaluate(f, pose_);
    out_frame_.values.fill(0.0f);
    for (std::size_t k = 0; k < kLiveLinkShapes; ++k)
      if (targetOf_[k]) out_frame_.values[k] = pose_.weights[*targetOf_[k]];
    const HeadAngles head = headAngles(f.output);
    out_frame_.values[kLiveLinkHeadYaw] = float(head.yaw / kDegreesPerRadian);
    out_frame_.values[kLiveLinkHeadPitch] = float(head.pitch / kDegreesPerRadian);
    out_frame_.values[kLiveLinkHeadRoll] = float(head.roll / kDegreesPerRadian);
    out_frame_.frame = std::int32_t(f.tick);
    sender_.send(encodeLiveLink(out_frame_));
  }

  std::string in_, out_;
  ArkitInput arkit_;
  std::array<std::optional<std::size_t>, kLiveLinkShapes> targetOf_{};
  UdpServer server_;
  UdpSender sender_;
  std::unique_ptr<StreamSources> sources_;
  BadPackets bad_{"livelink"};
  LiveLinkFrame frame_, latest_, out_frame_;
  std::optional<SourceId> latestSource_;
  std::vector<double> weights_;
  RigPose pose_;
  std::uint64_t frames_ = 0;
};

}  // namespace

std::unique_ptr<Plugin> makeLiveLinkPlugin() { return std::make_unique<LiveLinkPlugin>(); }

}  // namespace facsrig
