// The shipped viseme table loads, maps espeak-ng's IPA to visemes, and a
// broken table is refused with the file and JSON pointer of the problem.
#include "plugins/speech/viseme_table.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace facsrig::plugins::speech {
using namespace facsrig::core;
using namespace facsrig::plugins::speech;
namespace {

const std::string kTable = std::string(FACSRIG_SOURCE_ASSETS) + "/speech/visemes.json";

VisemeTable shipped() {
  auto t = VisemeTable::load(kTable);
  if (auto* e = std::get_if<std::string>(&t)) ADD_FAILURE() << *e;
  return std::get<VisemeTable>(t);
}

nlohmann::json minimal() {
  nlohmann::json j = {{"format", "facsrig-visemes/1"}, {"phonemes", {{"p", "PP"}}}, {"visemes", nlohmann::json::object()}};
  for (std::size_t i = 0; i < kVisemeCount; ++i) j["visemes"][std::string(visemeName(Viseme(i)))] = {{"aus", {{"AU25", 1}}}};
  return j;
}

std::string errorOf(const nlohmann::json& j) {
  auto t = VisemeTable::parse(j, "t.json");
  auto* e = std::get_if<std::string>(&t);
  return e ? *e : "";
}

TEST(VisemeTable, ShippedTableDrivesOnlyLowerFaceChannels) {
  const VisemeTable t = shipped();
  ASSERT_FALSE(t.channels().empty());
  for (ChannelId c : t.channels()) {
    const int code = channel(c).code;
    EXPECT_TRUE(code >= 10 && code <= 28) << channel(c).name;
    EXPECT_NE(code, 12) << "speech must leave the smile (AU12) to the expression";
  }
  const auto& pp = t.shape(Viseme::PP);
  const auto au26 = std::find(t.channels().begin(), t.channels().end(), *channelByName("AU26")) - t.channels().begin();
  EXPECT_EQ(pp.target[std::size_t(au26)], 0.0);  // jaw closed
  EXPECT_GT(t.shape(Viseme::aa).target[std::size_t(au26)], 2.0);  // jaw open
}

TEST(VisemeTable, MapsEspeakIpaWithMarksAndDiphthongs) {
  const VisemeTable t = shipped();
  using V = std::vector<Viseme>;
  EXPECT_EQ(t.visemesOf("b"), V{Viseme::PP});
  EXPECT_EQ(t.visemesOf("m"), V{Viseme::PP});
  EXPECT_EQ(t.visemesOf("ɑː"), V{Viseme::aa});
  EXPECT_EQ(t.visemesOf("ˈuː"), V{Viseme::ou});
  EXPECT_EQ(t.visemesOf("tʃ"), V{Viseme::CH});
  EXPECT_EQ(t.visemesOf("aɪ"), (V{Viseme::aa, Viseme::ih}));
  EXPECT_EQ(t.visemesOf("ɑːɹ"), (V{Viseme::aa, Viseme::RR}));  // split into known names
  EXPECT_EQ(t.visemesOf(""), V{Viseme::sil});
  EXPECT_TRUE(t.visemesOf("\xff\xfe").empty());  // nothing known: left to neighbours
}

TEST(VisemeTable, RefusesBrokenTablesNamingThePlace) {
  EXPECT_EQ(errorOf(minimal()), "");
  auto j = minimal();
  j["visemes"].erase("ou");
  EXPECT_EQ(errorOf(j), "t.json: /visemes: viseme ou is missing");
  j = minimal();
  j["visemes"]["PP"]["aus"]["AU99"] = 1;
  EXPECT_EQ(errorOf(j), "t.json: /visemes/PP/aus/AU99: unknown AU 'AU99'");
  j = minimal();
  j["visemes"]["aa"]["aus"]["AU25"] = 7;
  EXPECT_NE(errorOf(j).find("/visemes/aa/aus/AU25: expected a number in [0"), std::string::npos) << errorOf(j);
  j = minimal();
  j["phonemes"]["b"] = "XX";
  EXPECT_NE(errorOf(j).find("/phonemes/b: expected a viseme name"), std::string::npos);
  j = minimal();
  j["visemes"]["PP"]["speed"] = 1;
  EXPECT_EQ(errorOf(j), "t.json: /visemes/PP/speed: unknown key");
  j = minimal();
  j["format"] = "x";
  EXPECT_NE(errorOf(j).find("/format"), std::string::npos);
  auto missing = VisemeTable::load("/nonexistent/v.json");
  EXPECT_EQ(std::get<std::string>(missing), "/nonexistent/v.json: cannot open");
}

}  // namespace
}  // namespace facsrig::plugins::speech
