// `--record FILE`: every AU target change, from any source, to a timeline.
#pragma once

#include "runtime/plugin.hpp"

namespace facsrig::plugins::record {
std::unique_ptr<runtime::Plugin> makeRecordPlugin();
}
