// The template plug-in: copy this folder to start a new input or output.
// See docs/architecture.md, "Adding an input" and "Adding an output".
#pragma once

#include "runtime/plugin.hpp"

namespace facsrig::plugins::template_plugin {
std::unique_ptr<runtime::Plugin> makeTemplatePlugin();
}
