// Say events in timelines: the grammar (CSV and JSON, strict errors naming
// file:line) and the acceptance test on the head's mesh with the real
// espeak-ng: "smile, then at 1.0 s say a sentence" closes the lips at every
// bilabial of the sentence, at its place in the timeline, and the smile holds.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "model/gltf_loader.hpp"
#include "plugins/speech/lip_gap.hpp"
#include "plugins/speech/timeline_speech_render.hpp"

namespace facsrig {
using namespace facsrig::core;
using namespace facsrig::model;
using namespace facsrig::plugins::speech;
namespace {

using namespace facsrig::plugins::speech;
using namespace facsrig::session;

const std::string kAssets = FACSRIG_SOURCE_ASSETS;
constexpr double kFps = 30.0;

Timeline csv(const std::string& text) {
  auto r = parseTimelineCsv(text, "stim.csv", nullptr);
  if (auto* e = std::get_if<std::string>(&r)) ADD_FAILURE() << *e;
  return std::get<Timeline>(std::move(r));
}

std::string csvError(const std::string& text) {
  auto r = parseTimelineCsv(text, "stim.csv", nullptr);
  return std::holds_alternative<std::string>(r) ? std::get<std::string>(r) : "(parsed)";
}

std::string jsonError(const std::string& text) {
  auto r = parseTimelineJson(text, "stim.json");
  return std::holds_alternative<std::string>(r) ? std::get<std::string>(r) : "(parsed)";
}

TEST(TimelineSay, CsvSayColumnsAndTheLastColumnKeepsCommas) {
  const Timeline t = csv("time,AU12,speed,voice,rate,say\n0,3,0.2,,,\n1.0,,,en-gb,140,Hello, Bob. Mind the map.\n2,,,,,\"Quoted, too\"\n");
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_FALSE(t.rows[0].say);
  ASSERT_TRUE(t.rows[1].say);
  EXPECT_EQ(t.rows[1].say->text, "Hello, Bob. Mind the map.");
  EXPECT_EQ(t.rows[1].say->voice, "en-gb");
  EXPECT_EQ(t.rows[1].say->rate, 140);
  EXPECT_EQ(t.rows[2].say->text, "Quoted, too");
  EXPECT_FALSE(t.rows[2].say->rate);
  EXPECT_TRUE(hasSayEvents(t));
}

TEST(TimelineSay, JsonSayEvents) {
  auto r = parseTimelineJson(R"({"rows":[{"time":0,"aus":{"AU12":3}},{"time":1,"say":"Hi there.","voice":"en-us","rate":150}]})",
                             "stim.json");
  ASSERT_TRUE(std::holds_alternative<Timeline>(r)) << std::get<std::string>(r);
  const Timeline& t = std::get<Timeline>(r);
  ASSERT_TRUE(t.rows[1].say);
  EXPECT_EQ(t.rows[1].say->text, "Hi there.");
  EXPECT_EQ(t.rows[1].say->rate, 150);
}

TEST(TimelineSay, StrictErrorsNameThePlace) {
  EXPECT_EQ(csvError("time,say,voice\n0,,en-us\n"), "stim.csv:2: voice or rate without say (the text to speak)");
  EXPECT_EQ(csvError("time,say,rate\n0,hello,fast\n"), "stim.csv:2:9: field rate: rate must be whole words per minute, got \"fast\"");
  EXPECT_EQ(csvError("time,say,rate\n0,\"\",160\n"), "stim.csv:2:3: field say: say: the text is empty");
  // Commas only in the last column: elsewhere a text with commas is a field count error.
  EXPECT_NE(csvError("time,say,rate\n0,Hello, Bob,160\n").find("4 fields, but the header (line 1) has 3"), std::string::npos);
  EXPECT_EQ(jsonError(R"({"rows":[{"time":0,"say":""}]})"), "stim.json: /rows/0/say: must be the text to speak (a non-empty string)");
  EXPECT_EQ(jsonError(R"({"rows":[{"time":0,"say":"hi","rate":1.5}]})"), "stim.json: /rows/0/rate: must be whole words per minute");
  EXPECT_EQ(jsonError(R"({"rows":[{"time":0,"voice":"en-us"}]})"), "stim.json: /rows/0: voice or rate without say (the text to speak)");
}

struct Head {
  model::Model model = std::get<model::Model>(model::loadModel(kAssets + "/face/face.glb"));
  RigProfile profile = std::get<RigProfile>(RigProfile::load(kAssets + "/face/profile.json"));
  VisemeTable table = std::get<VisemeTable>(VisemeTable::load(kAssets + "/speech/visemes.json"));
};

TEST(TimelineSay, UnknownVoiceOrOverlongTextIsAnErrorWithTheLine) {
  Head h;
  std::string error;
  EXPECT_FALSE(SpokenTimeline::make(csv("time,AU12,voice,say\n0,3,,\n1,,xx-nope,Hello.\n"), h.table, 60, &error));
  EXPECT_EQ(error.rfind("stim.csv:3: say: voice 'xx-nope': not an espeak-ng voice", 0), 0u) << error;
  EXPECT_FALSE(SpokenTimeline::make(csv("time,say\n0," + std::string(601, 'a') + "\n"), h.table, 60, &error));
  EXPECT_NE(error.find("stim.csv:2: say: text is 601 bytes, over the limit of 600"), std::string::npos) << error;
}

TEST(TimelineSay, SmileThenSayClosesTheLipsAtEveryBilabialAndTheSmileHolds) {
  Head h;
  auto lips = test::loadLipPairs(kAssets + "/face", h.model);
  ASSERT_TRUE(std::holds_alternative<test::LipPairs>(lips)) << std::get<std::string>(lips);
  test::LipGauge gauge(h.model, h.profile, std::get<test::LipPairs>(lips));
  std::string error;
  auto spoken = SpokenTimeline::make(csv("time,AU6,AU12,speed,say\n0,2,3,1,\n1.0,,,,My mother made a map of the bay, Bob.\n"),
                                     h.table, 60, &error);
  ASSERT_TRUE(spoken) << error;
  ControllerConfig cc;
  cc.seed = 3;
  AuController face(cc);
  face.setSupported(h.profile.supportedChannels());
  face.idle().setAllEnabled(false);
  const double closedAt = gauge.gapMm(AuController().snapshot()) + 0.6;
  const auto frames = std::uint64_t(std::ceil((spoken->duration() + 1.0) * kFps));
  std::vector<double> gap;
  std::vector<FaceState> states;
  for (std::uint64_t k = 0; k < frames; ++k) {
    spoken->stepTo(face, k, kFps);
    states.push_back(face.snapshot());
    gap.push_back(gauge.gapMm(states.back()));
  }
  const ChannelId au12 = *channelByName("AU12L");
  // Before 1.0 s: a smile, the mouth still.
  EXPECT_LT(std::abs(gap[std::size_t(0.9 * kFps)] - gap[1]), 0.05);
  int bilabials = 0;
  double widest = -1e9;
  for (const Phoneme& p : spoken->clipOf(3).utterance.phonemes) {
    if (p.ipa != "p" && p.ipa != "b" && p.ipa != "m") continue;
    ++bilabials;
    const auto k = std::llround((1.0 + 0.5 * (p.start + p.end)) * kFps);  // the event's time plus the phoneme's
    double best = 1e9;
    for (long long i = k - 1; i <= k + 1; ++i) best = std::min(best, gap[std::size_t(i)]);
    widest = std::max(widest, best);
    EXPECT_LE(best, closedAt) << "/" << p.ipa << "/ at " << 1.0 + p.start << " s";
    EXPECT_DOUBLE_EQ(states[std::size_t(k)].current[au12], 3.0);  // the smile holds while it speaks
  }
  std::cout << bilabials << " bilabials in the timeline's sentence, widest gap " << widest << " mm (limit " << closedAt << ")\n";
  EXPECT_GE(bilabials, 6);
  // Open somewhere while speaking, closed before it.
  double widestOpen = 0;
  for (std::uint64_t k = std::uint64_t(1.0 * kFps); k < frames; ++k) widestOpen = std::max(widestOpen, gap[k]);
  EXPECT_GT(widestOpen, 4.0);
  EXPECT_DOUBLE_EQ(states.back().current[au12], 3.0);
}

}  // namespace
}  // namespace facsrig
