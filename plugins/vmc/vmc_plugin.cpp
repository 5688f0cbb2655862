#include "plugins/vmc/vmc_plugin.hpp"

#include <CLI/CLI.hpp>
#include <cctype>

#include "plugins/streams/head_pose.hpp"
#include "runtime/rig_runtime.hpp"
#include "plugins/streams/stream_input.hpp"
#include "plugins/vmc/vmc_receiver.hpp"

namespace facsrig::plugins::vmc {
namespace {

// VRM "perfect sync" spells ARKit names with a capital: BrowInnerUp.
std::string perfectSyncName(std::string name) {
  if (!name.empty()) name[0] = char(std::toupper(static_cast<unsigned char>(name[0])));
  return name;
}

class VmcPlugin : public runtime::Plugin {
 public:
  void addOptions(CLI::App& app) override {
    app.add_option("--vmc-in", in_, "Take the VMC protocol (blend shapes, head bone) on HOST:PORT (usually 39539)")
        ->type_name("HOST:PORT");
    app.add_option("--vmc-out", out_, "Send the face as VMC blend shapes and head bone every tick to HOST:PORT")
        ->type_name("HOST:PORT");
  }

  bool attach(runtime::RigRuntime& rig, std::string* error) override {
    if (in_.empty() && out_.empty()) return true;
    if (!arkit_.load(error)) return false;
    if (!in_.empty() && !attachInput(rig, error)) return false;
    if (!out_.empty() && !attachOutput(rig, error)) return false;
    return true;
  }

  void detach() override {
    if (receiver_)
      core::logInfo("vmc-in: " + std::to_string(packets_) + " packets, " + std::to_string(receiver_->frames()) + " frames, " +
              std::to_string(input_.refused()) + " refused, " + std::to_string(receiver_->unknownNames()) + " unknown names");
    if (!out_.empty())
      core::logInfo("vmc-out: " + std::to_string(sender_.sent()) + " bundles sent, " + std::to_string(sender_.dropped()) + " dropped");
  }

 private:
  bool attachInput(runtime::RigRuntime& rig, std::string* error) {
    receiver_ = std::make_unique<VmcReceiver>(arkit_);
    auto onPacket = [this](std::string_view packet, const std::string& peer, core::AuController& c) {
      return onBundle(packet, peer, c);
    };
    auto onTick = [this](core::AuController& c) {
      if (auto r = receiver_->frame(c)) c.apply(*r);
    };
    return input_.open(rig, "--vmc-in", in_, onPacket, onTick, error);
  }

  std::optional<std::string> onBundle(std::string_view packet, const std::string& peer, core::AuController& c) {
    ++packets_;
    std::string why;
    if (!decodeOsc(packet, messages_, &why) || !(why = VmcReceiver::check(messages_)).empty()) {
      input_.refuse(peer, why);
      return std::nullopt;
    }
    const auto source = input_.heard(peer);
    if (!source) return std::nullopt;
    for (const core::TargetRequest& r : receiver_->take(messages_, *source, c)) c.apply(r);
    return std::nullopt;
  }

  bool attachOutput(runtime::RigRuntime& rig, std::string* error) {
    for (const std::string& n : arkit_.profile().targetNames()) names_.push_back(perfectSyncName(n));
    tickHz_ = rig.controllerForSetup().config().tickHz;
    return openStreamOutput(rig, "--vmc-out", out_, sender_, [this](const core::FaceState& f) { sendFace(f); }, error);
  }

  void sendFace(const core::FaceState& f) {
    arkit_.profile().evaluate(f, pose_);
    bundle_.clear();
    bundle_.push_back({"/VMC/Ext/OK", {streams::oscInt(1)}});
    bundle_.push_back({"/VMC/Ext/T", {streams::oscFloat(double(f.tick) / tickHz_)}});
    for (std::size_t t = 0; t < names_.size(); ++t)
      bundle_.push_back({"/VMC/Ext/Blend/Val", {streams::oscString(names_[t]), streams::oscFloat(pose_.weights[t])}});
    bundle_.push_back({"/VMC/Ext/Blend/Apply", {}});
    const glm::quat q = streams::headQuat(streams::headAngles(f.output));
    bundle_.push_back({"/VMC/Ext/Bone/Pos",
                       {streams::oscString("Head"), streams::oscFloat(0), streams::oscFloat(0), streams::oscFloat(0), streams::oscFloat(q.x), streams::oscFloat(q.y),
                        streams::oscFloat(q.z), streams::oscFloat(q.w)}});
    sender_.send(encodeOscBundle(bundle_));
  }

  std::string in_, out_;
  streams::ArkitInput arkit_;
  streams::StreamInput input_{"vmc"};
  streams::UdpSender sender_;
  std::unique_ptr<VmcReceiver> receiver_;
  std::vector<streams::OscMessage> messages_, bundle_;
  std::vector<std::string> names_;
  core::RigPose pose_;
  std::uint64_t packets_ = 0;
  int tickHz_ = 60;
};

}  // namespace

std::unique_ptr<runtime::Plugin> makeVmcPlugin() { return std::make_unique<VmcPlugin>(); }

}  // namespace facsrig::plugins::vmc
