#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "input/report_learner.hpp"
#include "test_mappings.hpp"

using namespace facsrig;
using namespace facsrig::core;
using namespace facsrig::input;

TEST(ReportLearner, DiffNamesTheBytesAndBitsThatMoved) {
  const std::vector<std::uint8_t> a{1, 0x00, 0x10, 0x00}, b{1, 0x7f, 0x10, 0x04};
  auto d = diffReports(a, b, true);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].byte, 1);
  EXPECT_EQ(describeChange(d[0]), "report 1 byte 1: 00 -> 7f (bits 0-6)");
  EXPECT_EQ(describeChange(d[1]), "report 1 byte 3: 00 -> 04 (bit 2)");
}

TEST(ReportLearner, GuessesFieldsAndWritesALoadableSkeleton) {
  ReportLearner l(true);
  EXPECT_TRUE(l.feed(std::vector<std::uint8_t>{1, 0, 0, 0, 0, 0}).empty());  // the rest report
  for (int v = 0; v < 256; v += 17) l.feed(std::vector<std::uint8_t>{1, std::uint8_t(v), 0, 0, 0, 0});  // a fader
  l.feed(std::vector<std::uint8_t>{1, 0, 0, 0, 0x34, 0x12});                                          // a 16-bit axis
  l.feed(std::vector<std::uint8_t>{1, 0, 0x08, 0, 0, 0});                                             // a button
  const auto f = l.fields();
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(f[0].byte, 1);
  EXPECT_EQ(f[0].bits, 8);
  EXPECT_EQ(f[1].byte, 2);
  EXPECT_EQ(f[1].bit, 3);
  EXPECT_EQ(f[1].bits, 1);
  EXPECT_EQ(f[2].byte, 4);
  EXPECT_EQ(f[2].bits, 16);
  const std::string text = l.skeleton(0x16c0, 0x27dd, "my box").dump();
  auto m = parseMapping(text, "skeleton.json");
  ASSERT_TRUE(std::holds_alternative<Mapping>(m)) << std::get<std::string>(m);
  EXPECT_EQ(std::get<Mapping>(m).fields.size(), 3u);
  EXPECT_EQ(*std::get<Mapping>(m).match.vendorId, 0x16c0);
}

TEST(ReportLearner, AByteOfButtonsBecomesOneFieldPerButton) {
  ReportLearner l(false);
  l.feed(std::vector<std::uint8_t>{0x00, 0x80});
  l.feed(std::vector<std::uint8_t>{0x01, 0x80});  // button at bit 0
  l.feed(std::vector<std::uint8_t>{0x00, 0x80});
  l.feed(std::vector<std::uint8_t>{0x04, 0x80});  // button at bit 2
  l.feed(std::vector<std::uint8_t>{0x04, 0x7f});  // byte 1 moves several bits: a fader
  const auto f = l.fields();
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(f[0].bits, 1);
  EXPECT_EQ(f[0].bit, 0);
  EXPECT_EQ(f[1].bits, 1);
  EXPECT_EQ(f[1].bit, 2);
  EXPECT_EQ(f[2].byte, 1);
  EXPECT_EQ(f[2].bits, 8);
}
