#include "mapping_files.hpp"

#include <cstdlib>
#include <filesystem>

namespace facsrig {

std::string mappingsDir() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("FACSRIG_MAPPINGS"); env && *env) return env;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "facsrig" / "mappings";
    if (fs::exists(installed, ec)) return installed.string();
  }
  return FACSRIG_SOURCE_MAPPINGS;
}

bool loadMappingSet(const std::vector<std::string>& files, bool withDefault, std::vector<Mapping>& out, std::string* error) {
  std::vector<std::string> all = files;
  if (withDefault) all.push_back(mappingsDir() + "/" + kDefaultGamepadMapping);
  std::vector<Mapping> loaded;
  for (const std::string& f : all) {
    auto m = loadMapping(f);
    if (auto* e = std::get_if<std::string>(&m)) {
      *error = *e;
      return false;
    }
    loaded.push_back(std::move(std::get<Mapping>(m)));
  }
  out = std::move(loaded);
  return true;
}

}  // namespace facsrig
