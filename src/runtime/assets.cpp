#include "runtime/assets.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace facsrig::runtime {
namespace {

namespace fs = std::filesystem;

fs::path executablePath() {
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe;
}

// The build tree's marker: two lines, the source tree's assets/ and mappings/.
// Searched upwards from the executable so build-tree test binaries find it too.
bool readBuildMarker(const fs::path& exe, DataLocation& out) {
  std::error_code ec;
  int depth = 0;
  for (fs::path d = exe.parent_path(); !d.empty() && depth < 6; d = d.parent_path(), ++depth) {
    const fs::path marker = d / "facsrig-build-data.txt";
    if (fs::is_regular_file(marker, ec)) {
      std::ifstream in(marker);
      std::string assets, mappings;
      if (std::getline(in, assets) && std::getline(in, mappings) && fs::is_directory(assets, ec)) {
        out.assets = assets;
        out.mappings = mappings;
        out.origin = "build tree (" + marker.string() + ")";
        out.found = true;
        return true;
      }
    }
    if (d == d.root_path()) break;
  }
  return false;
}

DataLocation resolve() {
  DataLocation l;
  std::error_code ec;
  const fs::path exe = executablePath();
  const fs::path installed = exe.empty() ? fs::path("/usr/share/facsrig") : exe.parent_path().parent_path() / "share" / "facsrig";
  if (fs::is_directory(installed, ec)) {
    l.assets = installed.string();
    l.mappings = (installed / "mappings").string();
    l.origin = "installed, next to " + exe.string();
    l.found = true;
  } else if (!readBuildMarker(exe, l)) {
    l.assets = installed.string();
    l.mappings = (installed / "mappings").string();
    l.origin = "not found: no " + installed.string() + " (set FACSRIG_ASSETS to the data directory)";
  }
  if (const char* env = std::getenv("FACSRIG_ASSETS"); env && *env) {
    l.assets = env;
    l.origin = "$FACSRIG_ASSETS";
    l.found = fs::is_directory(env, ec);
  }
  if (const char* env = std::getenv("FACSRIG_MAPPINGS"); env && *env) l.mappings = env;
  return l;
}

}  // namespace

const DataLocation& dataLocation() {
  static const DataLocation l = resolve();
  return l;
}

std::string assetsDir() { return dataLocation().assets; }

std::string assetPath(const std::string& relative) { return assetsDir() + "/" + relative; }

std::string dataLocationReport() {
  const DataLocation& l = dataLocation();
  return "data: " + l.assets + " (" + l.origin + ")\nmappings: " + l.mappings;
}

}  // namespace facsrig::runtime
