// The rig profile of the ICT head: every AU of facsrig's catalog as weights
// of ICT's shapes (and the generated head-pose and nostril targets).
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace facegen {

struct AuRecipe {
  int au;
  bool lateral;                                        // written for _L, mirrored to _R
  std::vector<std::pair<std::string, double>> targets;  // name -> weight at intensity 5
  const char* how;                                     // for docs and NOTICE
};
const std::vector<AuRecipe>& auRecipes();

// "mouthSmile_L" -> "mouthSmile_R" (and back); names without a side unchanged.
std::string mirrorName(const std::string& name);

nlohmann::json makeProfile();

}  // namespace facegen
