// Where bundled assets (the default head, built-in profiles) are found.
#pragma once

#include <string>

namespace facsrig {

// $FACSRIG_ASSETS, else the source tree's assets/ (build tree runs), else
// <prefix>/share/facsrig next to the installed binary.
std::string assetsDir();
std::string assetPath(const std::string& relative);

}  // namespace facsrig
