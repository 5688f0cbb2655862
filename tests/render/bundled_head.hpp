// The repository's assets for render tests: where they are (FACSRIG_ASSETS
// overrides, as for the installed rig) and the bundled head, loaded once.
#pragma once

#include <string>

#include "model/model.hpp"

namespace facsrig::test {

std::string assetsDir();
// The bundled head (assets/face/face.glb), loaded on first use; null when
// the file is absent (the caller skips). Throws when it does not load.
const model::Model* bundledHead();
std::string bundledHeadPath();

}  // namespace facsrig::test
