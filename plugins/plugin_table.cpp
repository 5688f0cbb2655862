// The one table of plug-ins, in the order they attach (as SDL lists its
// joystick drivers). A new input or output is a folder under plugins/ and
// one line here.
#include "runtime/plugin.hpp"

#include "plugins/devices/device_plugin.hpp"
#include "plugins/livelink/livelink_plugin.hpp"
#include "plugins/osc/osc_plugin.hpp"
#include "plugins/panel/panel_plugin.hpp"
#include "plugins/record/record_plugin.hpp"
#include "plugins/speech/speech_plugin.hpp"
#include "plugins/vmc/vmc_plugin.hpp"

namespace facsrig {

// Declared by the runtime (src/runtime/plugin.hpp), which knows no plug-in.
std::vector<std::unique_ptr<runtime::Plugin>> runtime::makePlugins() {
  std::vector<std::unique_ptr<runtime::Plugin>> list;
  list.push_back(plugins::record::makeRecordPlugin());  // first, so it sees every change
  list.push_back(plugins::devices::makeDevicePlugin());
  list.push_back(plugins::speech::makeSpeechPlugin());
  list.push_back(plugins::osc::makeOscPlugin());
  list.push_back(plugins::vmc::makeVmcPlugin());
  list.push_back(plugins::livelink::makeLiveLinkPlugin());
  list.push_back(plugins::panel::makePanelPlugin());
  return list;
}

}  // namespace facsrig
