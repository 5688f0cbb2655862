#include "core/rig_profile.hpp"

#include <gtest/gtest.h>

using namespace facsrig;
using namespace facsrig::core;

namespace {
RigProfile ok(const std::string& text) {
  auto r = RigProfile::parse(text, "test.json");
  if (auto* e = std::get_if<std::string>(&r)) ADD_FAILURE() << *e;
  return std::get<RigProfile>(std::move(r));
}

std::string err(const std::string& text) {
  auto r = RigProfile::parse(text, "test.json");
  if (!std::holds_alternative<std::string>(r)) {
    ADD_FAILURE() << "accepted: " << text;
    return {};
  }
  return std::get<std::string>(r);
}

FaceState stateWith(std::initializer_list<std::pair<const char*, double>> values) {
  FaceState s;
  s.output.assign(channelCount(), 0.0);
  s.current = s.target = s.output;
  s.idleGain.fill(0.0);  // idle motion off unless a test turns it on
  for (auto [name, v] : values)
    {
      const auto ids = resolveAuKey(name).value();
      for (ChannelId c : ids) s.output[c] = v;
    }
  return s;
}

float weight(const RigProfile& p, const RigPose& pose, const std::string& target) {
  const auto& n = p.targetNames();
  return pose.weights[std::size_t(std::find(n.begin(), n.end(), target) - n.begin())];
}

const char* kSmall = R"({
  "format": "facsrig-profile/1",
  "name": "small",
  "ranges": {"smile": [-1, 1]},
  "channels": {
    "AU12": {"targets": {"smile": 1.0, "cheek": 0.5}},
    "AU26": {"targets": {"jaw": 1.0}, "curve": [[0, 0], [1, 0.5], [5, 1.0]]},
    "AU15": {"targets": {"smile": -0.8}},
    "AU51": {"rotate": [{"node": "head", "axis": [0, 1, 0], "degrees": 30}]}
  },
  "idle": {
    "mouth_L": {"targets": {"up": 0.4}, "negative": {"down": 0.2}},
    "neck_twist": {"center": -0.25, "rotate": [{"node": "head", "axis": [0, 2, 0], "degrees": 10}]}
  }
})";
}  // namespace

TEST(RigProfile, DefaultCurveIsIntensityOverFive) {
  RigProfile p = ok(kSmall);
  RigPose pose = p.evaluate(stateWith({{"AU12L", 2.5}}));
  EXPECT_FLOAT_EQ(weight(p, pose, "smile"), 0.5f);
  EXPECT_FLOAT_EQ(weight(p, pose, "cheek"), 0.25f);
  EXPECT_FLOAT_EQ(weight(p, pose, "jaw"), 0.0f);
}

TEST(RigProfile, PerChannelCurveIsPiecewiseLinear) {
  RigProfile p = ok(kSmall);
  EXPECT_FLOAT_EQ(weight(p, p.evaluate(stateWith({{"AU26", 1.0}})), "jaw"), 0.5f);
  EXPECT_FLOAT_EQ(weight(p, p.evaluate(stateWith({{"AU26", 3.0}})), "jaw"), 0.75f);
}

TEST(RigProfile, ContributionsSumAndClampToRange) {
  RigProfile p = ok(kSmall);
  // smile: AU12 (two channels share one target here, both at 5) = 2.0, clamped to 1.
  EXPECT_FLOAT_EQ(weight(p, p.evaluate(stateWith({{"AU12", 5.0}})), "smile"), 1.0f);
  EXPECT_FLOAT_EQ(weight(p, p.evaluate(stateWith({{"AU12", 5.0}})), "cheek"), 1.0f);
  // AU15 alone: 2 x -0.8, clamped to -1; cheek stays at its default [0, 1].
  EXPECT_FLOAT_EQ(weight(p, p.evaluate(stateWith({{"AU15", 5.0}})), "smile"), -1.0f);
  EXPECT_FLOAT_EQ(weight(p, p.evaluate(stateWith({{"AU12L", 2.5}, {"AU15L", 2.5}})), "smile"), 0.1f);
}

TEST(RigProfile, ZeroStateGivesZeroWeightsAndIdentityNodes) {
  RigProfile p = ok(kSmall);
  FaceState s = stateWith({});
  s.idleGain.fill(1.0);
  s.idleValue.fill(0.0);
  s.idleValue[std::size_t(IdleChannel::NeckTwist)] = -0.25;  // at its centre
  RigPose pose = p.evaluate(s);
  for (float w : pose.weights) EXPECT_EQ(w, 0.0f);
  ASSERT_EQ(pose.nodes.size(), 1u);
  EXPECT_EQ(pose.nodes[0].node, "head");
  EXPECT_FLOAT_EQ(pose.nodes[0].rotation.w, 1.0f);
}

TEST(RigProfile, NodeRotationScalesWithCurve) {
  RigProfile p = ok(kSmall);
  RigPose pose = p.evaluate(stateWith({{"AU51", 5.0}}));
  const glm::quat q = pose.nodes[0].rotation;
  EXPECT_NEAR(glm::degrees(glm::angle(q)), 30.0, 1e-3);
  EXPECT_NEAR(glm::axis(q).y, 1.0, 1e-5);
}

TEST(RigProfile, IdleChannelsUseCentreGainAndNegativeMap) {
  RigProfile p = ok(kSmall);
  FaceState s = stateWith({});
  s.idleGain.fill(1.0);
  s.idleValue[std::size_t(IdleChannel::MouthL)] = 0.5;
  s.idleValue[std::size_t(IdleChannel::NeckTwist)] = -0.25;
  EXPECT_FLOAT_EQ(weight(p, p.evaluate(s), "up"), 0.2f);
  s.idleValue[std::size_t(IdleChannel::MouthL)] = -0.5;
  RigPose neg = p.evaluate(s);
  EXPECT_FLOAT_EQ(weight(p, neg, "up"), 0.0f);
  EXPECT_FLOAT_EQ(weight(p, neg, "down"), 0.1f);
  s.idleGain[std::size_t(IdleBehaviour::Mouth)] = 0.5;
  EXPECT_FLOAT_EQ(weight(p, p.evaluate(s), "down"), 0.05f);
  s.idleValue[std::size_t(IdleChannel::NeckTwist)] = 0.75;  // v = 1 -> 10 degrees
  EXPECT_NEAR(glm::degrees(glm::angle(p.evaluate(s).nodes[0].rotation)), 10.0, 1e-3);
}

TEST(RigProfile, SupportsOnlyMappedChannels) {
  RigProfile p = ok(kSmall);
  EXPECT_TRUE(p.supports(*channelByName("AU12L")));
  EXPECT_TRUE(p.supports(*channelByName("AU12R")));
  EXPECT_TRUE(p.supports(*channelByName("AU26")));
  EXPECT_FALSE(p.supports(*channelByName("AU1L")));
  EXPECT_TRUE(RigProfile::permissive().supports(*channelByName("AU1L")));
}

TEST(RigProfile, CheckModelNamesMissingTargetsAndNodes) {
  RigProfile p = ok(kSmall);
  auto errors = p.checkModel({"smile", "cheek", "jaw", "up"}, {"root"}, "face.glb");
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0], "test.json: /idle/mouth_L/negative/down: morph target \"down\" not in model face.glb");
  EXPECT_EQ(errors[1], "test.json: /channels/AU51/rotate/0/node: node \"head\" not in model face.glb");
  EXPECT_TRUE(p.checkModel({"smile", "cheek", "jaw", "up", "down"}, {"head"}, "face.glb").empty());
}

TEST(RigProfileErrors, NotJsonGivesLineAndColumn) {
  const std::string e = err("{\n  \"format\": \"facsrig-profile/1\",\n  \"channels\": {,}\n}");
  EXPECT_NE(e.find("test.json: line 3, column 16"), std::string::npos) << e;
}

TEST(RigProfileErrors, NamesTheJsonPath) {
  EXPECT_EQ(err(R"({"channels": {}})"), "test.json: /format: missing (expected \"facsrig-profile/1\")");
  EXPECT_EQ(err(R"({"format": "facsrig-profile/2", "channels": {}})"), "test.json: /format: must be \"facsrig-profile/1\"");
  EXPECT_EQ(err(R"({"format": "facsrig-profile/1", "channels": {"AU3": {"targets": {}}}})"),
            "test.json: /channels/AU3: unknown AU channel (expected e.g. AU12, AU12L, AU26)");
  EXPECT_EQ(err(R"({"format": "facsrig-profile/1", "channels": {"AU1": {"targets": {"x": "big"}}}})"),
            "test.json: /channels/AU1/targets/x: must be a number, got string");
  EXPECT_EQ(err(R"({"format": "facsrig-profile/1", "channels": {"AU1": {"targets": {"x": 1}, "wat": 1}}})"),
            "test.json: /channels/AU1/wat: unknown key (expected targets, rotate, translate, curve)");
  EXPECT_EQ(err(R"({"format": "facsrig-profile/1", "channels": {"AU1": {"curve": [[0, 0], [0, 1]]}}})"),
            "test.json: /channels/AU1/curve/1/0: intensities must increase strictly");
  EXPECT_EQ(err(R"({"format": "facsrig-profile/1", "channels": {"AU12": {"targets": {}}, "AU12L": {"targets": {}}}})"),
            "test.json: /channels/AU12L: AU12L is mapped twice");
  EXPECT_EQ(err(R"({"format": "facsrig-profile/1", "channels": {"AU1": {}}, "idle": {"nose": {}}})"),
            "test.json: /idle/nose: unknown idle channel (expected mouth_L, mouth_R, eyelid_L, eyelid_R, neck_twist, neck_tilt)");
  EXPECT_EQ(err(R"({"format": "facsrig-profile/1", "channels": {}})"),
            "test.json: /channels: a profile must map at least one AU channel");
  EXPECT_EQ(err(R"({"format": "facsrig-profile/1", "channels": {"AU1": {"rotate": [{"node": "h", "axis": [0, 0, 0]}]}}})"),
            "test.json: /channels/AU1/rotate/0/axis: must not be zero");
  EXPECT_EQ(err(R"({"format": "facsrig-profile/1", "channels": {"AU1": {"targets": {"a": 1}}}, "ranges": {"b": [0, 1]}})"),
            "test.json: /ranges/b: range for a target no channel drives");
  EXPECT_EQ(err(R"([1, 2])"), "test.json: /: must be an object, got array");
  EXPECT_EQ(err(R"({"format": "facsrig-profile/1", "channels": {"AU1": {"targets": {"a/b": true}}}})"),
            "test.json: /channels/AU1/targets/a~1b: must be a number, got boolean");
}

TEST(RigProfileErrors, HugeNumbersAreNotFinite) {
  EXPECT_EQ(err(R"({"format": "facsrig-profile/1", "channels": {"AU1": {"targets": {"a": 1e999}}}})"),
            "test.json: line 1, column 75 (byte 75): number overflow parsing '1e999'");
}

TEST(RigProfileErrors, MissingFile) {
  auto r = RigProfile::load("/nonexistent/profile.json");
  ASSERT_TRUE(std::holds_alternative<std::string>(r));
  EXPECT_EQ(std::get<std::string>(r), "/nonexistent/profile.json: cannot open file: No such file or directory");
}
