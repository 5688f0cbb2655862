#include "run_extension.hpp"

#include "record_extension.hpp"

namespace facsrig {

std::vector<std::unique_ptr<RunExtension>> makeRunExtensions() {
  std::vector<std::unique_ptr<RunExtension>> list;
  // list.push_back(makeDeviceExtension());   (input issue)
  list.push_back(makeRecordExtension());
  return list;
}

}  // namespace facsrig
