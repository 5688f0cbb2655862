// The acceptance test, measured on the default head's mesh with the
// real espeak-ng: at every bilabial the lips close within one frame, they
// open for open vowels, a smile set before speaking stays while speaking,
// blinks go on, and after the end the mouth is back at the expression.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "model/gltf_loader.hpp"
#include "plugins/speech/lip_gap.hpp"
#include "plugins/speech/speech_player.hpp"

namespace facsrig::plugins::speech {
using namespace facsrig::core;
namespace {

const std::string kAssets = FACSRIG_SOURCE_ASSETS;
constexpr double kFps = 30.0;
constexpr double kClosedMm = 0.6;  // above the neutral (closed) mouth's gap
constexpr double kOpenMm = 4.0;

struct Head {
  model::Model model = std::get<model::Model>(model::loadModel(kAssets + "/face/face.glb"));
  RigProfile profile = std::get<RigProfile>(RigProfile::load(kAssets + "/face/profile.json"));
  VisemeTable table = std::get<VisemeTable>(VisemeTable::load(kAssets + "/speech/visemes.json"));
};

Head& head() {
  static Head h;
  return h;
}

test::LipGauge gauge() {
  auto lips = test::loadLipPairs(kAssets + "/face", head().model);
  if (auto* e = std::get_if<std::string>(&lips)) ADD_FAILURE() << *e;
  return test::LipGauge(head().model, head().profile, std::get<test::LipPairs>(lips));
}

// One sentence spoken at 60 Hz, sampled at 30 fps: the lip gap of every frame.
struct Spoken {
  std::shared_ptr<const SpeechClip> clip;
  std::vector<double> gap;      // per frame, mm
  std::vector<FaceState> face;  // per frame
  FaceState after;              // 1.5 s after the end
};

Spoken speak(const std::string& text, const std::vector<AuValue>& expression, int prerollTicks = 60) {
  Spoken s;
  std::string error;
  s.clip = makeClip({text, "en-us", 160}, head().table, &error);
  EXPECT_TRUE(s.clip) << error;
  if (!s.clip) return s;
  ControllerConfig cc;
  cc.seed = 7;
  AuController c(cc);
  c.setSupported(head().profile.supportedChannels());
  c.idle().setAllEnabled(false);
  c.idle().setEnabled(IdleBehaviour::Blink, true);
  c.apply(TargetRequest{expression, 1.0, false, kApiSource, std::nullopt});
  for (int i = 0; i < prerollTicks; ++i) c.tick();
  SpeechPlayer player;
  player.start(s.clip, c);
  const std::uint64_t first = c.tickCount() + 1;
  test::LipGauge g = gauge();
  const auto frames = std::uint64_t(std::ceil(s.clip->utterance.duration() * kFps));
  for (std::uint64_t k = 0; k < frames; ++k) {
    while (c.tickCount() < first + std::uint64_t(std::floor(double(k) * 60.0 / kFps + 1e-9))) {
      player.apply(c);
      c.tick();
    }
    s.face.push_back(c.snapshot());
    s.gap.push_back(g.gapMm(s.face.back()));
  }
  for (int i = 0; i < 90; ++i) {
    player.apply(c);
    c.tick();
  }
  EXPECT_FALSE(player.playing());
  s.after = c.snapshot();
  return s;
}

// The smallest / largest gap of the frames within one frame of time t.
double nearest(const std::vector<double>& gap, double t, bool smallest) {
  const auto k = std::llround(t * kFps);
  double best = smallest ? 1e9 : -1e9;
  for (long long i = k - 1; i <= k + 1; ++i)
    if (i >= 0 && i < (long long)gap.size()) best = smallest ? std::min(best, gap[std::size_t(i)]) : std::max(best, gap[std::size_t(i)]);
  return best;
}

bool isBilabial(const std::string& ipa) { return ipa == "p" || ipa == "b" || ipa == "m"; }

const char* kSentences[] = {
    "Bob bought a map.",
    "My mother made a pie by the bay.",
    "Peter picked a pot of plums for Pam.",
    "Father parked the car above the barn.",
};

TEST(SpeechLips, CloseAtEveryBilabialAndOpenForOpenVowels) {
  test::LipGauge g = gauge();
  FaceState neutral = AuController().snapshot();
  const double closedAt = g.gapMm(neutral) + kClosedMm;
  int bilabials = 0, vowels = 0;
  double worstClosed = -1e9, leastOpen = 1e9;
  for (const char* text : kSentences) {
    const Spoken s = speak(text, {});
    ASSERT_TRUE(s.clip);
    for (const Phoneme& p : s.clip->utterance.phonemes) {
      const double mid = 0.5 * (p.start + p.end);
      if (isBilabial(p.ipa)) {
        ++bilabials;
        worstClosed = std::max(worstClosed, nearest(s.gap, mid, true));
        EXPECT_LE(nearest(s.gap, mid, true), closedAt) << text << ": /" << p.ipa << "/ at " << mid << " s";
      }
    }
    // Open vowels: the "aa" viseme segments (a diphthong's open half too).
    for (const VisemeSegment& v : s.clip->track.segments()) {
      if (v.viseme != Viseme::aa || v.end - v.start < 0.05) continue;
      ++vowels;
      const double mid = 0.5 * (v.start + v.end);
      leastOpen = std::min(leastOpen, nearest(s.gap, mid, false));
      EXPECT_GE(nearest(s.gap, mid, false), kOpenMm) << text << ": /" << v.phoneme << "/ at " << mid << " s";
    }
  }
  std::cout << "neutral gap " << closedAt - kClosedMm << " mm; " << bilabials << " bilabials, widest " << worstClosed
            << " mm; " << vowels << " open vowels, narrowest " << leastOpen << " mm\n";
  EXPECT_GE(bilabials, 20);
  EXPECT_GE(vowels, 6);
}

TEST(SpeechLips, SmileStaysBlinksGoOnAndTheMouthReturnsToTheExpression) {
  const ChannelId au12 = *channelByName("AU12L"), au6 = *channelByName("AU6R"), au25 = *channelByName("AU25"),
                  au45 = *channelByName("AU45");
  const std::vector<AuValue> smile = {{au12, 3.0}, {*channelByName("AU12R"), 3.0}, {au6, 2.0}, {*channelByName("AU6L"), 2.0}, {au25, 1.0}};
  double blink = 0.0;
  bool moved = false;
  for (const char* text : kSentences) {
    const Spoken s = speak(text, smile, 300);  // idle blinks start about 6 s in
    ASSERT_TRUE(s.clip);
    for (const FaceState& f : s.face) {
      EXPECT_DOUBLE_EQ(f.current[au12], 3.0) << text;
      EXPECT_DOUBLE_EQ(f.current[au6], 2.0) << text;
      EXPECT_DOUBLE_EQ(f.target[au25], 1.0);  // the expression stays the target underneath
      moved = moved || std::abs(f.current[au25] - 1.0) > 0.5;
      blink = std::max(blink, f.output[au45]);
    }
    for (ChannelId c : head().table.channels()) {
      const double want = c == au25 ? 1.0 : 0.0;
      EXPECT_NEAR(s.after.current[c], want, 0.05) << text << ": " << channel(c).name << " after the end";
    }
    EXPECT_DOUBLE_EQ(s.after.current[au12], 3.0);
  }
  EXPECT_TRUE(moved);       // speech did drive the mouth
  EXPECT_GT(blink, 4.0);    // and the eyes still blinked while it spoke
}

}  // namespace
}  // namespace facsrig::plugins::speech
