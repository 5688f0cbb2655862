// Dominance-function coarticulation on hand-made segments (no espeak-ng):
// strong bilabials reach closure, the targets are reached in long segments,
// rounding starts before a rounded vowel, and the curve is smooth.
#include "plugins/speech/coarticulation.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace facsrig::plugins::speech {
using namespace facsrig::core;
using namespace facsrig::plugins::speech;
namespace {

const std::string kTable = std::string(FACSRIG_SOURCE_ASSETS) + "/speech/visemes.json";

struct Fixture {
  VisemeTable table = std::get<VisemeTable>(VisemeTable::load(kTable));
  std::size_t index(const char* name) const {
    const ChannelId c = *channelByName(name);
    return std::size_t(std::find(table.channels().begin(), table.channels().end(), c) - table.channels().begin());
  }
};

TEST(Coarticulation, ShortBilabialBetweenOpenVowelsStillCloses) {
  Fixture f;
  // "a-b-a": 200 ms vowels around a 60 ms /b/.
  MouthTrack track(f.table, {{Viseme::aa, 0.0, 0.2, "a"}, {Viseme::PP, 0.2, 0.26, "b"}, {Viseme::aa, 0.26, 0.46, "a"}}, 0.46);
  std::vector<double> v;
  track.valuesAt(0.23, v);
  EXPECT_LT(v[f.index("AU26")], 0.2);
  EXPECT_LT(v[f.index("AU25")], 0.2);
  EXPECT_GT(v[f.index("AU24")], 2.0);
  track.valuesAt(0.08, v);
  EXPECT_GT(v[f.index("AU26")], 3.0);  // the vowel reaches its jaw opening
}

TEST(Coarticulation, LipsRoundAheadOfARoundedVowel) {
  Fixture f;
  // "s-b-u": the rounding of /u/ is already there during /b/ (weak AU18 dominance).
  MouthTrack boo(f.table, {{Viseme::SS, 0.0, 0.15, "s"}, {Viseme::PP, 0.15, 0.22, "b"}, {Viseme::ou, 0.22, 0.45, "u"}}, 0.45);
  MouthTrack bee(f.table, {{Viseme::SS, 0.0, 0.15, "s"}, {Viseme::PP, 0.15, 0.22, "b"}, {Viseme::ih, 0.22, 0.45, "i"}}, 0.45);
  std::vector<double> u, i;
  boo.valuesAt(0.185, u);
  bee.valuesAt(0.185, i);
  EXPECT_GT(u[f.index("AU18")], 1.5);
  EXPECT_LT(i[f.index("AU18")], 0.5);
  EXPECT_LT(u[f.index("AU26")], 0.3);  // and still closed
}

TEST(Coarticulation, CurveHasNoJumpsBetweenTicks) {
  Fixture f;
  MouthTrack track(f.table, {{Viseme::aa, 0.0, 0.1, "a"}, {Viseme::ou, 0.1, 0.2, "u"}, {Viseme::FF, 0.2, 0.3, "f"}}, 0.3);
  std::vector<double> a, b;
  track.valuesAt(0.0, a);
  for (double t = 1.0 / 240; t < 0.3; t += 1.0 / 240) {
    track.valuesAt(t, b);
    for (std::size_t c = 0; c < a.size(); ++c) EXPECT_LT(std::abs(b[c] - a[c]), 1.2) << channel(f.table.channels()[c]).name << " at " << t;
    a = b;
  }
}

TEST(Coarticulation, SegmentsFromPhonemesSplitDiphthongsAndCountUnknowns) {
  Fixture f;
  int unknown = 0;
  const auto s = visemeSegments({{"b", 0.0, 0.1}, {"aɪ", 0.1, 0.3}, {"\xff", 0.3, 0.35}, {"", 0.35, 0.4}}, f.table, &unknown);
  ASSERT_EQ(s.size(), 5u);  // lead-in rest, b, a, ɪ, pause
  EXPECT_EQ(s[0].viseme, Viseme::sil);
  EXPECT_EQ(s[1].viseme, Viseme::PP);
  EXPECT_EQ(s[2].viseme, Viseme::aa);
  EXPECT_EQ(s[3].viseme, Viseme::ih);
  EXPECT_DOUBLE_EQ(s[3].start, 0.2);
  EXPECT_EQ(s[4].viseme, Viseme::sil);
  EXPECT_EQ(unknown, 1);
}

}  // namespace
}  // namespace facsrig::plugins::speech
