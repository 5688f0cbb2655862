// The one table of plug-ins, in the order they attach (as SDL lists its
// joystick drivers). A new input or output is a folder under plugins/ and
// one line here.
#include "plugin.hpp"

#include "devices/device_plugin.hpp"
#include "livelink/livelink_plugin.hpp"
#include "osc/osc_plugin.hpp"
#include "panel/panel_plugin.hpp"
#include "record/record_plugin.hpp"
#include "speech/speech_plugin.hpp"
#include "vmc/vmc_plugin.hpp"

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
