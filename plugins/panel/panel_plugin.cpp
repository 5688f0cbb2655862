// The panel as a plug-in: its options, the link into the engine (the "panel"
// source) and the window front end. Without a window it costs one idle tick
// hook and nothing else.
#include "plugins/panel/panel_plugin.hpp"

#include <CLI/CLI.hpp>
#include <filesystem>

#include "plugins/panel/panel_front_end.hpp"
#include "plugins/panel/panel_link.hpp"
#include "runtime/rig_runtime.hpp"

namespace facsrig::plugins::panel {
namespace {

class PanelPlugin : public runtime::Plugin {
 public:
  void addOptions(CLI::App& app) override {
    app.add_flag("--panel", open_, "Start the window with the control panel (F1) open");
    app.add_option("--panel-dir", settings_.directory,
                   "Where the panel writes recordings, screenshots and saved faces (default: the current directory)")
        ->type_name("DIR");
  }

  bool attach(runtime::RigRuntime& rig, std::string* error) override {
    std::error_code ec;
    if (!std::filesystem::is_directory(settings_.directory, ec)) {
      *error = "--panel-dir " + settings_.directory + ": not a directory";
      return false;
    }
    link_ = std::make_unique<PanelLink>(rig);
    frontEnd_ = std::make_shared<PanelFrontEnd>(*link_, settings_, open_);
    rig.addWindowFrontEnd(frontEnd_);
    return true;
  }

  void detach() override {
    frontEnd_.reset();
    link_.reset();  // closes a recording still running
  }

 private:
  bool open_ = false;
  PanelSettings settings_;
  std::unique_ptr<PanelLink> link_;
  std::shared_ptr<PanelFrontEnd> frontEnd_;
};

}  // namespace

std::unique_ptr<runtime::Plugin> makePanelPlugin() { return std::make_unique<PanelPlugin>(); }

}  // namespace facsrig::plugins::panel
