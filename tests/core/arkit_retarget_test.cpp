// ARKit -> AU retargeting on the bundled ARKit profile: every single AU at
// 1-5 goes through the profile to ARKit weights and back within 0.1, except
// the channels the profile makes indistinguishable (listed as aliases).
#include "core/arkit_retarget.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "core/au_catalog.hpp"

namespace facsrig {
using namespace facsrig::core;
namespace {

RigProfile arkitProfile() {
  auto p = RigProfile::load(std::string(FACSRIG_SOURCE_ASSETS) + "/profiles/arkit.json");
  if (auto* e = std::get_if<std::string>(&p)) ADD_FAILURE() << *e;
  return std::get<RigProfile>(std::move(p));
}

std::vector<double> weightsOf(const RigProfile& profile, const std::vector<double>& intensities) {
  FaceState s;
  s.output = intensities;
  const RigPose pose = profile.evaluate(s);
  return {pose.weights.begin(), pose.weights.end()};
}

double worstError(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = 0;
  for (std::size_t c = 0; c < a.size(); ++c) worst = std::max(worst, std::abs(a[c] - b[c]));
  return worst;
}

TEST(ArkitRetarget, EverySingleAuRoundTripsWithinATenth) {
  const RigProfile profile = arkitProfile();
  const ArkitRetarget retarget(profile);
  std::set<ChannelId> aliased;
  for (const auto& a : retarget.aliases()) aliased.insert(a.channel);
  int checked = 0, skipped = 0;
  double worst = 0;
  for (const AuInfo& au : auCatalog()) {
    std::vector<std::string> keys = {"AU" + std::to_string(au.code)};
    if (au.lateral) keys.push_back(keys[0] + "L"), keys.push_back(keys[0] + "R");
    for (const std::string& key : keys) {
      const auto ids = *resolveAuKey(key);
      if (!profile.supports(ids.front()) || !profile.mapping(ids.front())->targets.size()) continue;
      bool alias = false;
      for (ChannelId c : ids) alias |= aliased.count(c) > 0;
      // One half of AU1 (both halves drive browInnerUp) comes back as AU1 at half.
      alias |= ids.size() == 1 && retarget.tied(ids[0]);
      // Both eyes closed (AU43 on both sides) is the blink AU45's pattern.
      if (alias || key == "AU43") {
        ++skipped;
        continue;
      }
      for (int level = 1; level <= 5; ++level) {
        std::vector<double> in(channelCount(), 0.0);
        for (ChannelId c : ids) in[c] = level;
        const auto out = retarget.solve(weightsOf(profile, in));
        const double error = worstError(in, out);
        EXPECT_LE(error, 0.1) << key << " at " << level;
        worst = std::max(worst, error);
        ++checked;
      }
    }
  }
  EXPECT_GE(checked, 5 * 40);
  EXPECT_LE(skipped, 16);
  std::printf("round trip: %d AU/intensity pairs within 0.1 (worst %.2g), %d AU keys aliased, %zu unknowns\n", checked,
              worst, skipped, retarget.unknowns());
}

TEST(ArkitRetarget, AliasesComeBackAsTheirStrongerTwin) {
  const RigProfile profile = arkitProfile();
  const ArkitRetarget retarget(profile);
  std::map<std::string, std::string> alias;
  for (const auto& a : retarget.aliases()) alias[channel(a.channel).name] = channel(a.as).name;
  EXPECT_EQ(alias["AU46L"], "AU43L");
  EXPECT_EQ(alias["AU11R"], "AU10R");
  EXPECT_EQ(alias["AU25"], "AU26");
  // AU41L at 5 closes the lid to 0.3: AU43L at 1.5.
  std::vector<double> in(channelCount(), 0.0);
  in[*channelByName("AU41L")] = 5;
  const auto out = retarget.solve(weightsOf(profile, in));
  EXPECT_NEAR(out[*channelByName("AU43L")], 1.5, 0.05);
}

TEST(ArkitRetarget, ExpressionsOfSeveralAusRoundTrip) {
  const RigProfile profile = arkitProfile();
  const ArkitRetarget retarget(profile);
  const std::vector<std::vector<std::pair<const char*, double>>> faces = {
      {{"AU6", 3}, {"AU12", 4}},                          // happiness
      {{"AU1", 2}, {"AU4", 2}, {"AU15", 3}},              // sadness
      {{"AU1", 4}, {"AU2", 4}, {"AU5", 3}, {"AU27", 2}},  // surprise
      {{"AU4", 3}, {"AU7", 2}, {"AU23", 3}},              // anger
      {{"AU12L", 2.5}, {"AU14R", 1}},                     // asymmetric
  };
  for (const auto& face : faces) {
    std::vector<double> in(channelCount(), 0.0);
    for (auto [key, v] : face) {
      const std::vector<ChannelId> ids = *resolveAuKey(key);
      for (ChannelId c : ids) in[c] = v;
    }
    const auto out = retarget.solve(weightsOf(profile, in));
    EXPECT_LE(worstError(in, out), 0.1) << face.front().first;
  }
}

TEST(ArkitRetarget, HostileWeightsGiveBoundedIntensities) {
  const RigProfile profile = arkitProfile();
  const ArkitRetarget retarget(profile);
  std::vector<double> w(retarget.targetCount(), 7.0);
  w[0] = std::nan("");
  w[1] = -3.0;
  w[2] = INFINITY;
  const auto out = retarget.solve(w);
  ASSERT_EQ(out.size(), channelCount());
  for (double v : out) {
    EXPECT_TRUE(std::isfinite(v));
    EXPECT_GE(v, 0.0);
    EXPECT_LE(v, 5.0);
  }
  EXPECT_TRUE(retarget.solve({}).size() == channelCount());  // short input: missing weights are 0
}

TEST(ArkitRetarget, FindsTargetsInEverySpelling) {
  const RigProfile profile = arkitProfile();
  const ArkitRetarget retarget(profile);
  const auto t = retarget.target("eyeBlinkLeft");
  ASSERT_TRUE(t);
  EXPECT_EQ(retarget.target("eyeBlink_L"), t);
  EXPECT_EQ(retarget.target("EyeBlinkLeft"), t);
  EXPECT_FALSE(retarget.target("eyeBlinkMiddle"));
}

}  // namespace
}  // namespace facsrig
