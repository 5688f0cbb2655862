#include "assets.hpp"

#include <cstdlib>
#include <filesystem>

namespace facsrig {

std::string assetsDir() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("FACSRIG_ASSETS"); env && *env) return env;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "facsrig";
    if (fs::exists(installed, ec)) return installed.string();
  }
  return FACSRIG_SOURCE_ASSETS;
}

std::string assetPath(const std::string& relative) { return assetsDir() + "/" + relative; }

}  // namespace facsrig
