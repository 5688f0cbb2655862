#include "plugins/livelink/livelink_plugin.hpp"

#include <CLI/CLI.hpp>
#include <cmath>

#include "plugins/streams/arkit_input.hpp"
#include "plugins/streams/head_pose.hpp"
#include "plugins/livelink/livelink_packet.hpp"
#include "runtime/rig_runtime.hpp"
#include "plugins/streams/stream_input.hpp"

namespace facsrig::plugins::livelink {
namespace {

constexpr double kDegreesPerRadian = 180.0 / M_PI;

class LiveLinkPlugin : public runtime::Plugin {
 public:
  void addOptions(CLI::App& app) override {
    app.add_option("--livelink", in_, "Take Live Link Face packets (iPhone) on HOST:PORT (the app sends to port 11111)")
        ->type_name("HOST:PORT");
    app.add_option("--livelink-out", out_, "Send the face as Live Link Face packets (subject \"facsrig\") to HOST:PORT")
        ->type_name("HOST:PORT");
  }

  bool attach(runtime::RigRuntime& rig, std::string* error) override {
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
      core::logInfo("livelink: " + std::to_string(frames_) + " frames, " + std::to_string(input_.refused()) + " refused");
    if (!out_.empty())
      core::logInfo("livelink-out: " + std::to_string(sender_.sent()) + " packets sent, " + std::to_string(sender_.dropped()) + " dropped");
  }

 private:
  bool attachInput(runtime::RigRuntime& rig, std::string* error) {
    auto onPacket = [this](std::string_view packet, const std::string& peer, core::AuController&) {
      return onFrame(packet, peer);
    };
    auto onTick = [this](core::AuController& c) {
      if (latestSource_) applyLatest(c);
    };
    return input_.open(rig, "--livelink", in_, onPacket, onTick, error);
  }

  std::optional<std::string> onFrame(std::string_view packet, const std::string& peer) {
    std::string why;
    if (!parseLiveLink(packet, frame_, &why)) {
      input_.refuse(peer, why);
      return std::nullopt;
    }
    const auto source = input_.heard(peer);
    if (!source) return std::nullopt;
    latest_ = frame_;  // only the newest frame of a tick is solved
    latestSource_ = source;
    ++frames_;
    return std::nullopt;
  }

  void applyLatest(core::AuController& c) {
    std::fill(weights_.begin(), weights_.end(), 0.0);
    for (std::size_t k = 0; k < kLiveLinkShapes; ++k)
      if (targetOf_[k]) weights_[*targetOf_[k]] = latest_.values[k];
    const streams::HeadAngles head{latest_.values[kLiveLinkHeadYaw] * kDegreesPerRadian,
                          latest_.values[kLiveLinkHeadPitch] * kDegreesPerRadian,
                          latest_.values[kLiveLinkHeadRoll] * kDegreesPerRadian};
    std::vector<core::AuValue> extra;
    for (const core::AuValue& v : headAus(head))
      if (c.supported(v.channel)) extra.push_back(v);
    c.apply(arkit_.request(weights_, extra, *latestSource_, c));
    latestSource_.reset();
  }

  bool attachOutput(runtime::RigRuntime& rig, std::string* error) {
    out_frame_.deviceId = "facsrig";
    out_frame_.subject = "facsrig";
    out_frame_.fps = rig.controllerForSetup().config().tickHz;
    return openStreamOutput(rig, "--livelink-out", out_, sender_, [this](const core::FaceState& f) { sendFace(f); }, error);
  }

  void sendFace(const core::FaceState& f) {
    arkit_.profile().evaluate(f, pose_);
    out_frame_.values.fill(0.0f);
    for (std::size_t k = 0; k < kLiveLinkShapes; ++k)
      if (targetOf_[k]) out_frame_.values[k] = pose_.weights[*targetOf_[k]];
    const streams::HeadAngles head = streams::headAngles(f.output);
    out_frame_.values[kLiveLinkHeadYaw] = float(head.yaw / kDegreesPerRadian);
    out_frame_.values[kLiveLinkHeadPitch] = float(head.pitch / kDegreesPerRadian);
    out_frame_.values[kLiveLinkHeadRoll] = float(head.roll / kDegreesPerRadian);
    out_frame_.frame = std::int32_t(f.tick);
    sender_.send(encodeLiveLink(out_frame_));
  }

  std::string in_, out_;
  streams::ArkitInput arkit_;
  std::array<std::optional<std::size_t>, kLiveLinkShapes> targetOf_{};
  streams::StreamInput input_{"livelink"};
  streams::UdpSender sender_;
  LiveLinkFrame frame_, latest_, out_frame_;
  std::optional<core::SourceId> latestSource_;
  std::vector<double> weights_;
  core::RigPose pose_;
  std::uint64_t frames_ = 0;
};

}  // namespace

std::unique_ptr<runtime::Plugin> makeLiveLinkPlugin() { return std::make_unique<LiveLinkPlugin>(); }

}  // namespace facsrig::plugins::livelink
