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

std::vector<std::unique_ptr<Plugin>> makePlugins() {
  std::vector<std::unique_ptr<Plugin>> list;
  list.push_back(makeRecordPlugin());  // first, so it sees every change
  list.push_back(makeDevicePlugin());
  list.push_back(makeSpeechPlugin());
  list.push_back(makeOscPlugin());
  list.push_back(makeVmcPlugin());
  list.push_back(makeLiveLinkPlugin());
  list.push_back(makePanelPlugin());
  return list;
}

}  // namespace facsrig
