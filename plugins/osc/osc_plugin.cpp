#include "plugins/osc/osc_plugin.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "core/au_catalog.hpp"
#include "core/intensity.hpp"
#include "plugins/osc/osc_address_space.hpp"
#include "core/presets.hpp"
#include "runtime/rig_runtime.hpp"
#include "plugins/streams/stream_input.hpp"

namespace facsrig::plugins::osc {
namespace {

using nlohmann::json;

constexpr double kChangeThreshold = 5e-4;     // OSC out: smaller moves are not sent

// The API applies one command at a time; a bundle must apply whole, so every
// command in it is checked here with the API's own parsers first.
std::string precheck(const json& cmd, const core::AuController& c) {
  try {
    const std::string& name = cmd["cmd"].get_ref<const std::string&>();
    if (name == "set") {
      core::TargetRequest r;
      r.values = core::Api::parseAus(cmd["aus"], "/aus");
      if (cmd.contains("speed")) r.speed = core::Api::parseSpeed(cmd["speed"], "/speed");
      return c.check(r);
    }
    if (name == "preset") {
      if (!core::findPreset(cmd["name"].get<std::string>())) return "/name: unknown preset \"" + cmd["name"].get<std::string>() + "\"";
      if (cmd.contains("intensity")) {
        auto v = core::parseIntensity(cmd["intensity"]);
        if (auto* e = std::get_if<std::string>(&v)) return "/intensity: " + *e;
      }
      if (cmd.contains("speed")) core::Api::parseSpeed(cmd["speed"], "/speed");
    }
    if (name == "reset" && cmd.contains("speed")) core::Api::parseSpeed(cmd["speed"], "/speed");
    if (name == "idle") {
      for (const auto& [key, _] : cmd.items()) {
        bool known = key == "cmd" || key == "all";
        for (std::size_t b = 0; b < core::kIdleBehaviourCount; ++b) known |= key == idleBehaviourName(core::IdleBehaviour(b));
        if (!known) return "/" + key + ": unknown idle behaviour (blink, mouth, eyelids, neck, all)";
      }
    }
  } catch (const core::ParseError& e) {
    return e.what();
  }
  return {};
}

class OscPlugin : public runtime::Plugin {
 public:
  void addOptions(CLI::App& app) override {
    app.add_option("--osc", in_, "Take OSC commands (/facsrig/au/AU12 f, ...) on HOST:PORT (loopback unless a host is given)")
        ->type_name("HOST:PORT");
    app.add_option("--osc-out", out_, "Send changed AU values as OSC (/facsrig/au/AU12L f), one bundle per tick, to HOST:PORT")
        ->type_name("HOST:PORT");
  }

  bool attach(runtime::RigRuntime& rig, std::string* error) override {
    rig_ = &rig;
    if (!in_.empty() && !attachInput(rig, error)) return false;
    if (!out_.empty() && !attachOutput(rig, error)) return false;
    return true;
  }

  void detach() override {
    if (!in_.empty())
      core::logInfo("osc: " + std::to_string(packets_) + " packets, " + std::to_string(applied_) + " commands applied, " +
              std::to_string(input_.refused()) + " refused");
    if (!out_.empty())
      core::logInfo("osc-out: " + std::to_string(sender_.sent()) + " bundles sent, " + std::to_string(sender_.dropped()) + " dropped");
  }

 private:
  bool attachInput(runtime::RigRuntime& rig, std::string* error) {
    auto onPacket = [this](std::string_view packet, const std::string& peer, core::AuController& c) {
      return onCommands(packet, peer, c);
    };
    return input_.open(rig, "--osc", in_, onPacket, nullptr, error);
  }

  bool attachOutput(runtime::RigRuntime& rig, std::string* error) {
    sent_.assign(core::channelCount(), NAN);
    return openStreamOutput(rig, "--osc-out", out_, sender_, [this](const core::FaceState& f) { sendChanges(f); }, error);
  }

  std::optional<std::string> onCommands(std::string_view packet, const std::string& peer, core::AuController& c) {
    ++packets_;
    std::string why;
    if (!decodeOsc(packet, messages_, &why)) {
      input_.refuse(peer, why);
      return std::nullopt;
    }
    std::vector<json> commands;
    for (const streams::OscMessage& m : messages_) {
      auto cmd = oscToCommand(m, &why);
      if (cmd) why = precheck(*cmd, c);
      if (!cmd || !why.empty()) {
        input_.refuse(peer, (cmd ? m.path + ": " : std::string()) + why + (messages_.size() > 1 ? " (whole bundle refused)" : ""));
        return std::nullopt;
      }
      commands.push_back(std::move(*cmd));
    }
    // A say is checked whole only by the speech plug-in (espeak-ng knows the
    // voices), so it cannot share a bundle that must apply whole.
    if (commands.size() > 1 &&
        std::any_of(commands.begin(), commands.end(), [](const json& j) { return j["cmd"] == "say"; })) {
      input_.refuse(peer, "/facsrig/say: send it alone, not in a bundle with other messages (whole bundle refused)");
      return std::nullopt;
    }
    const auto source = input_.heard(peer);
    if (!source) return std::nullopt;
    std::vector<streams::OscMessage> replies;
    for (const json& cmd : commands) {
      // A deferred reply (say: after synthesis) that refuses counts like any refusal.
      const json reply = rig_->api().command(cmd, *source, [this, peer](const json& later) {
        if (!later.value("ok", false)) input_.refuse(peer, later.value("error", std::string("refused")));
      });
      if (!reply.value("ok", false)) input_.refuse(peer, reply.value("error", std::string("refused")));
      else ++applied_;
      if (cmd["cmd"] == "get") replies = oscReply(reply);
    }
    if (replies.empty()) return std::nullopt;
    return encodeOscBundle(replies);
  }

  void sendChanges(const core::FaceState& f) {
    std::vector<streams::OscMessage> changed;
    for (core::ChannelId c = 0; c < f.output.size() && c < sent_.size(); ++c) {
      const double v = f.output[c];
      if (!std::isnan(sent_[c]) && std::abs(v - sent_[c]) < kChangeThreshold) continue;
      sent_[c] = v;
      changed.push_back({"/facsrig/au/" + core::channel(c).name, {streams::oscFloat(v)}});
    }
    if (!changed.empty()) sender_.send(encodeOscBundle(changed));
  }

  std::string in_, out_;
  runtime::RigRuntime* rig_ = nullptr;
  streams::StreamInput input_{"osc"};
  streams::UdpSender sender_;
  std::vector<streams::OscMessage> messages_;
  std::vector<double> sent_;
  std::uint64_t packets_ = 0, applied_ = 0;
};

}  // namespace

std::unique_ptr<runtime::Plugin> makeOscPlugin() { return std::make_unique<OscPlugin>(); }

}  // namespace facsrig::plugins::osc
