// A fill-in plug-in, complete and tested but not in the table (so `facsrig`
// does not grow a demo option). It shows every part a real one has:
//   input:  `--template-set AU12=2,AU1=1` sets targets once, as the named
//           source "template", through a tick hook;
//   output: a frame observer counts published frames and the last AU12 value;
//   status: a line for the window overlay; detach: a one-line summary.
// To make a new plug-in: copy the folder, rename, fill in, add one line to
// plugins/plugin_table.cpp and one add_subdirectory to plugins/CMakeLists.txt.
#include "plugins/template/template_plugin.hpp"

#include <CLI/CLI.hpp>
#include <memory>

#include "core/au_catalog.hpp"
#include "core/au_list.hpp"
#include "core/log.hpp"
#include "runtime/rig_runtime.hpp"

namespace facsrig::plugins::template_plugin {
namespace {

class TemplatePlugin : public runtime::Plugin {
 public:
  void addOptions(CLI::App& app) override {
    app.add_option("--template-set", spec_, "Set AU targets once at start (AU=V,...), as the source \"template\"")
        ->type_name("AU=V,...");
  }

  bool attach(runtime::RigRuntime& rig, std::string* error) override {
    if (spec_.empty()) return true;  // not asked for: attach nothing
    // Parse and check everything before the rig starts: a bad option refuses
    // to start rather than applying half.
    auto values = core::parseAuList(spec_);
    if (auto* e = std::get_if<std::string>(&values)) {
      *error = "--template-set: " + *e;
      return false;
    }
    core::TargetRequest request;
    request.values = std::get<std::vector<core::AuValue>>(values);
    request.speed = 1.0;
    request.merge = true;
    request.source = rig.registerSource("template");
    if (std::string why = rig.controllerForSetup().check(request); !why.empty()) {
      *error = "--template-set " + spec_ + ": " + why;
      return false;
    }
    auto pending = std::make_shared<std::optional<core::TargetRequest>>(std::move(request));
    rig.addTickHook([pending](core::AuController& c) {  // input: before the tick
      if (*pending) c.apply(**pending);
      pending->reset();
    });
    au12_ = core::channelByName("AU12L").value_or(0);
    rig.addFrameObserver([this](const core::FaceState& f) {  // output: after publishing
      ++frames_;
      lastAu12_ = f.current[au12_];
    });
    rig.setStatus("template", "on");
    rig_ = &rig;
    return true;
  }

  void detach() override {
    if (rig_) core::logInfo("template: " + std::to_string(frames_) + " frames observed, AU12 " + std::to_string(lastAu12_));
  }

 private:
  std::string spec_;
  runtime::RigRuntime* rig_ = nullptr;
  core::ChannelId au12_ = 0;
  std::uint64_t frames_ = 0;
  double lastAu12_ = 0.0;
};

}  // namespace

std::unique_ptr<runtime::Plugin> makeTemplatePlugin() { return std::make_unique<TemplatePlugin>(); }

}  // namespace facsrig::plugins::template_plugin
