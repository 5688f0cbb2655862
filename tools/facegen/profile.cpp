#include "profile.hpp"

namespace facegen {

using nlohmann::json;

std::string mirrorName(const std::string& n) {
  if (n.size() > 2 && n[n.size() - 2] == '_') {
    const char s = n.back();
    if (s == 'L') return n.substr(0, n.size() - 1) + "R";
    if (s == 'R') return n.substr(0, n.size() - 1) + "L";
  }
  return n;
}

// Judged against FACS (what the muscle does), not only ICT's table: see
// docs/face.md, "How the Action Units are made".
const std::vector<AuRecipe>& auRecipes() {
  static const std::vector<AuRecipe> r = {
      {1, true, {{"browInnerUp_L", 1.0}}, "ICT browInnerUp"},
      {2, true, {{"browOuterUp_L", 1.0}}, "ICT browOuterUp"},
      {4, true, {{"browDown_L", 1.0}}, "ICT browDown"},
      {5, true, {{"eyeWide_L", 1.0}}, "ICT eyeWide"},
      {6, true, {{"cheekRaiser_L", 1.0}, {"cheekSquint_L", 0.3}}, "ICT cheekRaiser + 0.3 cheekSquint (lower-lid bulge)"},
      {7, true, {{"eyeSquint_L", 1.0}}, "ICT eyeSquint"},
      {9, true, {{"noseSneer_L", 1.0}, {"mouthUpperUp_L", 0.15}}, "ICT noseSneer + 0.15 mouthUpperUp (the upper lip rises with the nose wing)"},
      {10, true, {{"mouthUpperUp_L", 0.9}, {"mouthShrugUpper", 0.2}}, "ICT mouthUpperUp + 0.2 mouthShrugUpper per side"},
      {11, true, {{"mouthUpperUp_L", 0.4}, {"mouthSmile_L", 0.15}, {"cheekRaiser_L", 0.1}},
       "combination: 0.4 mouthUpperUp + 0.15 mouthSmile + 0.1 cheekRaiser (mid-lateral upper lip up, furrow deepened)"},
      {12, true, {{"mouthSmile_L", 1.0}}, "ICT mouthSmile"},
      {13, true, {{"mouthSmile_L", 0.6}, {"cheekPuff_L", 0.6}, {"mouthUpperUp_L", 0.1}},
       "combination: 0.6 mouthSmile + 0.6 cheekPuff + 0.1 mouthUpperUp (corner pulled up sharply, cheek puffed)"},
      {14, true, {{"mouthDimple_L", 1.0}}, "ICT mouthDimple"},
      {15, true, {{"mouthFrown_L", 1.0}}, "ICT mouthFrown"},
      {16, true, {{"mouthLowerDown_L", 1.0}}, "ICT mouthLowerDown"},
      {17, false, {{"mouthShrugLower", 1.0}}, "ICT mouthShrugLower"},
      {18, false, {{"mouthPucker", 1.0}}, "ICT mouthPucker"},
      {20, true, {{"mouthStretch_L", 1.0}}, "ICT mouthStretch"},
      {22, false, {{"mouthFunnel", 1.0}}, "ICT mouthFunnel"},
      {23, false,
       {{"mouthPress_L", 0.5}, {"mouthPress_R", 0.5}, {"mouthRollUpper", 0.2}, {"mouthRollLower", 0.2}, {"mouthPucker", 0.15}},
       "combination: 0.5 mouthPress + 0.2 mouthRoll (red parts narrowed) + 0.15 mouthPucker (lips tightened toward the midline)"},
      {24, false, {{"mouthPress_L", 1.0}, {"mouthPress_R", 1.0}, {"mouthShrugLower", 0.15}},
       "ICT mouthPress + 0.15 mouthShrugLower (lips pressed together)"},
      {25, false,
       {{"jawOpen", 0.06}, {"mouthLowerDown_L", 0.45}, {"mouthLowerDown_R", 0.45}, {"mouthUpperUp_L", 0.2}, {"mouthUpperUp_R", 0.2}},
       "combination: 0.45 mouthLowerDown + 0.2 mouthUpperUp + 0.06 jawOpen (lips part, jaw nearly still)"},
      {26, false, {{"jawOpen", 0.45}, {"mouthLowerDown_L", 0.15}, {"mouthLowerDown_R", 0.15}},
       "0.45 jawOpen + 0.15 mouthLowerDown (relaxed jaw drop, lips parted)"},
      {27, false, {{"jawOpen", 1.0}, {"mouthStretch_L", 0.25}, {"mouthStretch_R", 0.25}},
       "ICT jawOpen at full + 0.25 mouthStretch (mouth stretched wide open)"},
      {28, false, {{"mouthRollLower", 1.0}, {"mouthRollUpper", 1.0}}, "ICT mouthRollLower + mouthRollUpper"},
      {38, true, {{"nostrilDilate_L", 1.0}}, "generated: nostril wing pushed 1.5 mm outward (ICT has no shape)"},
      {39, false, {{"nostrilCompress", 1.0}}, "generated: both nostril wings pulled 1 mm inward (ICT has no shape)"},
      {41, true, {{"eyeBlink_L", 0.4}}, "0.4 eyeBlink (upper lid lowered)"},
      {42, true, {{"eyeBlink_L", 0.75}, {"eyeSquint_L", 0.2}}, "0.75 eyeBlink + 0.2 eyeSquint (a slit)"},
      {43, true, {{"eyeBlink_L", 1.0}}, "ICT eyeBlink (closed)"},
      {44, true, {{"eyeSquint_L", 0.9}, {"eyeBlink_L", 0.3}}, "0.9 eyeSquint + 0.3 eyeBlink (squint)"},
      {45, false, {{"eyeBlink_L", 1.0}, {"eyeBlink_R", 1.0}}, "ICT eyeBlink, both eyes"},
      {46, true, {{"eyeBlink_L", 1.0}, {"cheekRaiser_L", 0.35}, {"browDown_L", 0.2}},
       "combination: eyeBlink + 0.35 cheekRaiser + 0.2 browDown, one side (wink)"},
      {51, false, {{"neckTurnLeft", 1.0}}, "node head turns 30 degrees about the upper neck; neckTurnLeft keeps the neck's cut in place"},
      {52, false, {{"neckTurnRight", 1.0}}, "as AU51, to the right"},
      {53, false, {{"neckUp", 1.0}}, "node head pitches 20 degrees up, neckUp"},
      {54, false, {{"neckDown", 1.0}}, "node head pitches 20 degrees down, neckDown"},
      {55, false, {{"neckTiltLeft", 1.0}}, "node head rolls 20 degrees, neckTiltLeft"},
      {56, false, {{"neckTiltRight", 1.0}}, "as AU55, to the right"},
      {57, false, {{"neckForward", 1.0}}, "node head 2 cm forward, neckForward"},
      {58, false, {{"neckBack", 1.0}}, "node head 2 cm back, neckBack"},
      {61, false, {{"eyesTurnLeft", 1.0}, {"eyeLookOut_L", 1.0}, {"eyeLookIn_R", 1.0}},
       "generated eyesTurnLeft (eyeballs 25 degrees) + ICT eyeLookOut_L + eyeLookIn_R (the lids follow)"},
      {62, false, {{"eyesTurnRight", 1.0}, {"eyeLookIn_L", 1.0}, {"eyeLookOut_R", 1.0}}, "as AU61, to the right"},
      {63, false, {{"eyesUp", 1.0}, {"eyeLookUp_L", 1.0}, {"eyeLookUp_R", 1.0}}, "generated eyesUp (20 degrees) + ICT eyeLookUp"},
      {64, false, {{"eyesDown", 1.0}, {"eyeLookDown_L", 1.0}, {"eyeLookDown_R", 1.0}}, "generated eyesDown (20 degrees) + ICT eyeLookDown"},
  };
  return r;
}

json makeProfile() {
  json p = json::object();
  p["format"] = "facsrig-profile/1";
  p["name"] = "facsrig default head (ICT-FaceKit)";
  // FACS intensities: A trace, B slight, C marked, D severe, E maximum; A and B are narrow bands.
  auto curve = [](std::initializer_list<double> f) {
    json c = json::array();
    int i = 0;
    for (double x : f) c.push_back(json::array({i++, x}));
    return c;
  };
  p["curve"] = curve({0.0, 0.12, 0.3, 0.55, 0.8, 1.0});
  json ch = json::object();
  for (const AuRecipe& r : auRecipes()) {
    const std::string base = "AU" + std::to_string(r.au);
    json t = json::object();
    for (const auto& [name, w] : r.targets) t[name] = w;
    json c = {{"targets", t}};
    auto rot = [](double x, double y, double z, double deg) {
      return json::array({json{{"node", "head"}, {"axis", {x, y, z}}, {"degrees", deg}}});
    };
    switch (r.au) {
      case 51: c["rotate"] = rot(0, 1, 0, 30); break;
      case 52: c["rotate"] = rot(0, 1, 0, -30); break;
      case 53: c["rotate"] = rot(1, 0, 0, -20); break;
      case 54: c["rotate"] = rot(1, 0, 0, 20); break;
      case 55: c["rotate"] = rot(0, 0, -1, 20); break;
      case 56: c["rotate"] = rot(0, 0, 1, 20); break;
      case 57: c["translate"] = json::array({json{{"node", "head"}, {"offset", {0, 0, 0.02}}}}); break;
      case 58: c["translate"] = json::array({json{{"node", "head"}, {"offset", {0, 0, -0.02}}}}); break;
      default: break;
    }
    if (r.au >= 51) c["curve"] = curve({0.0, 0.2, 0.4, 0.6, 0.8, 1.0});
    if (r.au == 26 || r.au == 45) c["curve"] = curve({0.0, 0.2, 0.45, 0.7, 0.9, 1.0});
    if (r.lateral) {
      ch[base + "L"] = c;
      json m = json::object();
      for (const auto& [name, w] : r.targets) m[mirrorName(name)] = w;
      json cr = c;
      cr["targets"] = m;
      ch[base + "R"] = cr;
    } else {
      ch[base] = c;
    }
  }
  p["channels"] = ch;
  json idle = json::object();
  for (const char* s : {"L", "R"}) {
    const std::string S(s);
    idle["mouth_" + S] = {{"targets", {{"mouthSmile_" + S, 0.12}}}, {"negative", {{"mouthFrown_" + S, 0.12}}}};
    // The eyelid walk rests near m = -1: v = m + 1 in [0, 2].
    idle["eyelid_" + S] = {{"center", -1.0}, {"targets", {{"eyeSquint_" + S, 0.12}}}};
  }
  // Small head motion through the neck targets (30 / 20 degrees at weight 1).
  // Rotation v x 6 degrees about the head node; the neck target (30 degrees at 1) follows as 0.2 v,
  // which is exact at v = 1 and close to it below (the angle is small).
  idle["neck_twist"] = {{"center", -0.25},
                        {"rotate", json::array({json{{"node", "head"}, {"axis", {0, 1, 0}}, {"degrees", 6}}})},
                        {"targets", {{"neckTurnLeft", 0.2}}}, {"negative", {{"neckTurnRight", 0.2}}}};
  idle["neck_tilt"] = {{"center", -0.25},
                       {"rotate", json::array({json{{"node", "head"}, {"axis", {0, 0, -1}}, {"degrees", 4}}})},
                       {"targets", {{"neckTiltLeft", 0.2}}}, {"negative", {{"neckTiltRight", 0.2}}}};
  p["idle"] = idle;
  return p;
}

}  // namespace facegen
