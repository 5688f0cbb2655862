// Where bundled data (the default head, built-in profiles, shipped mappings)
// is found. The binary carries no source-tree path: an installed binary looks
// next to itself (<prefix>/bin/facsrig -> <prefix>/share/facsrig), so a moved
// prefix still works; a build-tree binary finds the marker file CMake writes
// at the top of the build tree. `facsrig --version` prints which was used.
#pragma once

#include <string>

namespace facsrig::runtime {

struct DataLocation {
  std::string assets;    // directory with face/, profiles/
  std::string mappings;  // directory with the shipped mapping files
  std::string origin;    // how it was found, for --version and error messages
  bool found = false;    // false: `assets` is where it was expected (messages name it)
};

// Resolved once: $FACSRIG_ASSETS / $FACSRIG_MAPPINGS, else <exe>/../share/facsrig,
// else the build tree's marker (facsrig-build-data.txt in a parent directory).
const DataLocation& dataLocation();
std::string assetsDir();
std::string assetPath(const std::string& relative);
// The lines `facsrig --version` adds after the version: where data comes from.
std::string dataLocationReport();

}  // namespace facsrig::runtime
