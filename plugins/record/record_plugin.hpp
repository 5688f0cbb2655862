// `--record FILE`: every AU target change, from any source, to a timeline.
#pragma once

#include "runtime/plugin.hpp"

namespace facsrig {
std::unique_ptr<Plugin> makeRecordPlugin();
}
