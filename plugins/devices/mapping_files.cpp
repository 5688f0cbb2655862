#include "plugins/devices/mapping_files.hpp"

#include "runtime/assets.hpp"

namespace facsrig::plugins::devices {

std::string mappingsDir() { return runtime::dataLocation().mappings; }

bool loadMappingSet(const std::vector<std::string>& files, bool withDefault, std::vector<input::Mapping>& out, std::string* error) {
  std::vector<std::string> all = files;
  if (withDefault) all.push_back(mappingsDir() + "/" + kDefaultGamepadMapping);
  std::vector<input::Mapping> loaded;
  for (const std::string& f : all) {
    auto m = input::loadMapping(f);
    if (auto* e = std::get_if<std::string>(&m)) {
      *error = *e;
      return false;
    }
    loaded.push_back(std::move(std::get<input::Mapping>(m)));
  }
  out = std::move(loaded);
  return true;
}

}  // namespace facsrig::plugins::devices
