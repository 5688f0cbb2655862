// The control panel (F1 in the live window, --panel to start with it open):
// pose, blend and record the face by pointing and clicking (docs/panel.md).
#pragma once

#include <memory>

#include "runtime/plugin.hpp"

namespace facsrig::plugins::panel {

std::unique_ptr<runtime::Plugin> makePanelPlugin();

}  // namespace facsrig::plugins::panel
