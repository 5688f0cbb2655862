// A face holding given AU values exactly: the state `render --aus` draws and
// the landmark check reads, with no dynamics and no idle motion.
#pragma once

#include <span>

#include "core/au_controller.hpp"

namespace facsrig::core {

// target = current = output = `values`, every other channel at 0.
FaceState stillFace(std::span<const AuValue> values);

}  // namespace facsrig::core
