#include "vmc_plugin.hpp"

#include <cctype>

#include "head_pose.hpp"
#include "rig_runtime.hpp"
#include "stream_endpoint.hpp"
#include "stream_sources.hpp"
#include "udp_sender.hpp"
#include "vmc_receiver.hpp"

namespace facsrig {
namespace {

constexpr std::size_t kPacketsPerTick = 256;  // bounded work per tick; one solve per tick

// VRM "perfect sync" spells ARKit names with a capital: BrowInnerUp.
std::string perfectSyncName(std::string name) {
  if (!name.empty()) name[0] = char(std::toupper(static_cast<unsigned char>(name[0])));
  return name;
}

class VmcPlugin : public Plugin {
 public:
  void addOptions(CLI::App& app) override {
    app.add_option("--vmc-in", in_, "Take the VMC protocol (blend shapes, head bone) on HOST:PORT (usually 39539)")
        ->type_name("HOST:PORT");
    app.add_option("--vmc-out", out_, "Send the face as VMC blend shapes and head bone every tick to HOST:PORT")
        ->type_name("HOST:PORT");
  }

  bool attach(RigRuntime& rig, std::string* error) override {
    if (in_.empty() && out_.empty()) return true;
    if (!arkit_.load(error)) return false;
    if (!in_.empty() && !attachInput(rig, error)) return false;
    if (!out_.empty() && !attachOutput(rig, error)) return false;
    return true;
  }

  void detach() override {
    if (receiver_)
      logInfo("vmc-in: " + std::to_string(packets_) + " packets, " + std::to_string(receiver_->frames()) + " frames, " +
              std::to_string(bad_.total()) + " refused, " + std::to_string(receiver_->unknownNames()) + " unknown names");
    if (!out_.empty())
      logInfo("vmc-out: " + std::to_string(sender_.sent()) + " bundles sent, " + std::to_string(sender_.dropped()) + " dropped");
  }

 private:
  bool attachInput(RigRuntime& rig, std::string* error) {
    auto at = parseStreamEndpoint("--vmc-in", in_, error);
    if (!at) return false;
    std::string why;
    if (!server_.open(*at, &why)) {
      *error = "--vmc-in " + in_ + ": " + why;
      return false;
    }
    sources_ = std::make_unique<StreamSources>(rig, "vmc");
    receiver_ = std::make_unique<VmcReceiver>(arkit_);
    rig.addTickHook([this](AuController& c) {
      server_.poll([&](std::string_view packet) { return onPacket(packet, c); }, kPacketsPerTick);
      if (auto r = receiver_->frame(c)) c.apply(*r);
      sources_->releaseSilent(c);
    });
    rig.setStatus("vmc-in", at->host + ":" + std::to_string(server_.port()));
    return true;
  }

  std::optional<std::string> onPacket(std::string_view packet, AuController& c) {
    ++packets_;
    const std::string peer = server_.peer();
    std::string why;
    if (!decodeOsc(packet, messages_, &why) || !(why = VmcReceiver::check(messages_)).empty()) {
      bad_.count(peer, why);
      return std::nullopt;
    }
    const auto source = sources_->heard(peer);
    if (!source) {
      bad_.count(peer, "too many senders");
      return std::nullopt;
    }
    for (const TargetRequest& r : receiver_->take(messages_, *source, c)) c.apply(r);
    return std::nullopt;
  }

  bool attachOutput(RigRuntime& rig, std::string* error) {
    auto to = parseStreamEndpoint("--vmc-out", out_, error);
    if (!to) return false;
    std::string why;
    if (!sender_.open(*to, &why)) {
      *error = "--vmc-out " + out_ + ": " + why;
      return false;
    }
    for (const std::string& n : arkit_.profile().targetNames()) names_.push_back(perfectSyncName(n));
    tickHz_ = rig.controllerForSetup().config().tickHz;
    rig.addFrameObserver([this](const FaceState& f) { sendFace(f); });
    rig.setStatus("vmc-out", to->host + ":" + std::to_string(to->port));
    return true;
  }

  void sendFace(const FaceState& f) {
    arkit_.profile().evaluate(f, pose_);
    bundle_.clear();
    bundle_.push_back({"/VMC/Ext/OK", {oscInt(1)}});
    bundle_.push_back({"/VMC/Ext/T", {oscFloat(double(f.tick) / tickHz_)}});
    for (std::size_t t = 0; t < names_.size(); ++t)
      bundle_.push_back({"/VMC/Ext/Blend/Val", {oscString(names_[t]), oscFloat(pose_.weights[t])}});
    bundle_.push_back({"/VMC/Ext/Blend/Apply", {}});
    const glm::quat q = headQuat(headAngles(f.output));
    bundle_.push_back({"/VMC/Ext/Bone/Pos",
                       {oscString("Head"), oscFloat(0), oscFloat(0), oscFloat(0), oscFloat(q.x), oscFloat(q.y),
                        oscFloat(q.z), oscFloat(q.w)}});
    sender_.send(encodeOscBundle(bundle_));
  }

  std::string in_, out_;
  ArkitInput arkit_;
  UdpServer server_;
  UdpSender sender_;
  std::unique_ptr<StreamSources> sources_;
  std::unique_ptr<VmcReceiver> receiver_;
  BadPackets bad_{"vmc-in"};
  std::vector<OscMessage> messages_, bundle_;
  std::vector<std::string> names_;
  RigPose pose_;
  std::uint64_t packets_ = 0;
  int tickHz_ = 60;
};

}  // namespace

std::unique_ptr<Plugin> makeVmcPlugin() { return std::make_unique<VmcPlugin>(); }

}  // namespace facsrig
