// What a MappingEngine shows a display: the live value of a control and a
// binding's shaped drive. Read on the simulation thread (the engine's own).
#include "input/mapping_engine.hpp"

namespace facsrig::input {

std::optional<double> MappingEngine::controlInput(std::string_view control) const {
  auto it = controlIndex_.find(std::string(control));
  if (it == controlIndex_.end() || !known_[it->second]) return std::nullopt;
  return value_[it->second];
}

double MappingEngine::bindingDrive(const Binding& b) const {
  auto it = controlIndex_.find(b.control);
  if (it == controlIndex_.end() || (!known_[it->second] && !b.shaping.latch)) return 0.0;
  return controlValue(b, it->second);
}

}  // namespace facsrig::input
