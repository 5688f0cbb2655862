#include "run_extension.hpp"

#include "device_extension.hpp"

namespace facsrig {

std::vector<std::unique_ptr<RunExtension>> makeRunExtensions() {
  std::vector<std::unique_ptr<RunExtension>> list;
  list.push_back(makeDeviceExtension());
  // list.push_back(makeRecorderExtension()); (sessions issue)
  return list;
}

}  // namespace facsrig
