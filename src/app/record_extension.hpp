// The recorder run extension (`--record FILE`).
#pragma once

#include <memory>

#include "run_extension.hpp"

namespace facsrig {

std::unique_ptr<RunExtension> makeRecordExtension();

}  // namespace facsrig
