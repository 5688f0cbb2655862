// The real espeak-ng: audio and timed IPA phonemes; bad requests refused
// before synthesis, an unknown voice by espeak-ng itself.
#include "plugins/speech/espeak_synth.hpp"

#include <gtest/gtest.h>

namespace facsrig::plugins::speech {
using namespace facsrig::plugins::speech;
namespace {

TEST(EspeakSynth, GivesAudioAndTimedPhonemes) {
  std::string error;
  auto u = synthesize({"Bob bought a map.", "en-us", 160}, &error);
  ASSERT_TRUE(u) << error;
  EXPECT_EQ(u->sampleRate, 22050);
  EXPECT_GT(u->duration(), 0.6);
  EXPECT_LT(u->duration(), 3.0);
  int bilabials = 0;
  double last = -1.0;
  for (const Phoneme& p : u->phonemes) {
    EXPECT_GE(p.start, last);
    EXPECT_GE(p.end, p.start);
    EXPECT_LE(p.end, u->duration() + 1e-9);
    last = p.start;
    bilabials += p.ipa == "b" || p.ipa == "m" || p.ipa == "p";
  }
  EXPECT_EQ(bilabials, 5);  // b-b, b, m, p
  // Again in the same process: espeak-ng's internal state shifts a few
  // samples (a fresh process gives identical bytes: render --say relies on that).
  auto again = synthesize({"Bob bought a map.", "en-us", 160}, &error);
  ASSERT_TRUE(again);
  EXPECT_NEAR(double(again->samples.size()), double(u->samples.size()), 0.01 * double(u->samples.size()));
  EXPECT_EQ(again->phonemes.size(), u->phonemes.size());
}

TEST(EspeakSynth, FasterRateIsShorter) {
  std::string error;
  auto slow = synthesize({"The quick brown fox jumps over the lazy dog.", "en-us", 120}, &error);
  auto fast = synthesize({"The quick brown fox jumps over the lazy dog.", "en-us", 300}, &error);
  ASSERT_TRUE(slow && fast) << error;
  EXPECT_LT(fast->duration(), slow->duration() * 0.7);
}

TEST(EspeakSynth, RefusesBadRequestsWithAReason) {
  std::string error;
  EXPECT_FALSE(synthesize({"", "en-us", 160}, &error));
  EXPECT_EQ(error, "text is empty");
  EXPECT_FALSE(synthesize({std::string(kMaxSayBytes + 1, 'a'), "en-us", 160}, &error));
  EXPECT_EQ(error, "text is 601 bytes, over the limit of 600");
  EXPECT_FALSE(synthesize({"hi", "en-us", 1000}, &error));
  EXPECT_EQ(error, "rate 1000 is outside 80-450 words per minute");
  EXPECT_FALSE(synthesize({"hi", "xx-nope", 160}, &error));
  EXPECT_EQ(error, "voice 'xx-nope': not an espeak-ng voice (espeak-ng --voices lists them)");
  EXPECT_FALSE(synthesize({"hi", "../../etc", 160}, &error));
  EXPECT_NE(error.find("may contain only"), std::string::npos);
  EXPECT_FALSE(synthesize({std::string("a\0b", 3), "en-us", 160}, &error));
  EXPECT_EQ(error, "text contains a NUL byte");
  // Still works after refusals.
  EXPECT_TRUE(synthesize({"hi", "en-us", 160}, &error)) << error;
}

}  // namespace
}  // namespace facsrig::plugins::speech
