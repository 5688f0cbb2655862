#include "run_extension.hpp"

#include "device_extension.hpp"
#include "record_extension.hpp"

namespace facsrig {

std::vector<std::unique_ptr<RunExtension>> makeRunExtensions() {
  std::vector<std::unique_ptr<RunExtension>> list;
  list.push_back(makeRecordExtension());  // first, so it sees every change
  list.push_back(makeDeviceExtension());
  return list;
}

}  // namespace facsrig
