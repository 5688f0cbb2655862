#include "profile.hpp"

#include <string>

namespace facegen {

using nlohmann::json;

json makeProfile() {
  json p = json::object();
  p["format"] = "facsrig-profile/1";
  p["name"] = "facsrig default head (MakeHuman hm08)";
  // FACS intensities: A trace, B slight, C marked, D severe, E maximum. The scale is not
  // linear: A and B are narrow bands, C-D cover most of the range (FACS 2002 manual).
  p["curve"] = json::array({json::array({0, 0.0}), json::array({1, 0.12}), json::array({2, 0.3}),
                            json::array({3, 0.55}), json::array({4, 0.8}), json::array({5, 1.0})});
  json ch = json::object();
  const int lateral[] = {1, 2, 4, 5, 6, 7, 9, 10, 11, 12, 13, 14, 15, 16, 20, 38, 41, 42, 43, 44, 46};
  const int midline[] = {17, 18, 22, 23, 24, 25, 26, 27, 28, 39, 45};
  for (int au : lateral)
    for (const char* s : {"L", "R"}) {
      const std::string t = "AU" + std::to_string(au) + "_" + s;
      json c = {{"targets", {{t, 1.0}}}};
      if (au == 12) c["targets"]["AU6_" + std::string(s)] = 0.1;  // Duchenne-neutral hint of cheek
      ch["AU" + std::to_string(au) + s] = c;
    }
  for (int au : midline) ch["AU" + std::to_string(au)] = {{"targets", {{"AU" + std::to_string(au), 1.0}}}};
  // Jaw drop reads well early; lips part is small and quick.
  ch["AU26"]["curve"] = json::array({json::array({0, 0.0}), json::array({1, 0.15}), json::array({2, 0.35}),
                                     json::array({3, 0.6}), json::array({4, 0.82}), json::array({5, 1.0})});
  // Blink: closed means closed; the curve is steep at the top so B-C already hide most of the iris.
  ch["AU45"]["curve"] = json::array({json::array({0, 0.0}), json::array({1, 0.2}), json::array({2, 0.45}),
                                     json::array({3, 0.7}), json::array({4, 0.9}), json::array({5, 1.0})});
  auto rot = [](const char* node, double x, double y, double z, double deg) {
    return json{{"node", node}, {"axis", {x, y, z}}, {"degrees", deg}};
  };
  auto lin = json::array({json::array({0, 0.0}), json::array({5, 1.0})});
  ch["AU51"] = {{"rotate", {rot("head", 0, 1, 0, 45)}}, {"curve", lin}};
  ch["AU52"] = {{"rotate", {rot("head", 0, -1, 0, 45)}}, {"curve", lin}};
  ch["AU53"] = {{"rotate", {rot("head", -1, 0, 0, 25)}}, {"curve", lin}};
  ch["AU54"] = {{"rotate", {rot("head", 1, 0, 0, 30)}}, {"curve", lin}};
  ch["AU55"] = {{"rotate", {rot("head", 0, 0, -1, 25)}}, {"curve", lin}};
  ch["AU56"] = {{"rotate", {rot("head", 0, 0, 1, 25)}}, {"curve", lin}};
  ch["AU57"] = {{"translate", {{{"node", "head"}, {"offset", {0, 0, 0.025}}}}}, {"curve", lin}};
  ch["AU58"] = {{"translate", {{{"node", "head"}, {"offset", {0, 0, -0.025}}}}}, {"curve", lin}};
  ch["AU61"] = {{"rotate", {rot("eye_L", 0, 1, 0, 30), rot("eye_R", 0, 1, 0, 30)}}, {"curve", lin}};
  ch["AU62"] = {{"rotate", {rot("eye_L", 0, -1, 0, 30), rot("eye_R", 0, -1, 0, 30)}}, {"curve", lin}};
  ch["AU63"] = {{"rotate", {rot("eye_L", -1, 0, 0, 25), rot("eye_R", -1, 0, 0, 25)}}, {"curve", lin}};
  ch["AU64"] = {{"rotate", {rot("eye_L", 1, 0, 0, 25), rot("eye_R", 1, 0, 0, 25)}}, {"curve", lin}};
  p["channels"] = ch;
  json idle = json::object();
  for (const char* s : {"L", "R"}) {
    const std::string S(s);
    idle["mouth_" + S] = {{"targets", {{"idle_mouth_up_" + S, 0.6}}},
                          {"negative", {{"idle_mouth_down_" + S, 0.6}}}};
    // The eyelid walk rests near m = -1: v = m + 1 in [0, 2].
    idle["eyelid_" + S] = {{"center", -1.0}, {"targets", {{"idle_squint_" + S, 0.4}}}};
  }
  idle["neck_twist"] = {{"center", -0.25}, {"rotate", {rot("head", 0, 1, 0, 6)}}};
  idle["neck_tilt"] = {{"center", -0.25}, {"rotate", {rot("head", 0, 0, 1, 4)}}};
  p["idle"] = idle;
  return p;
}

}  // namespace facegen
