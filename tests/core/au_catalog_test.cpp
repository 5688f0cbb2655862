#include "core/au_catalog.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>

#include "core/intensity.hpp"

using namespace facsrig;
using namespace facsrig::core;

TEST(AuCatalog, KnowsEveryFacsMainCode) {
  const std::vector<int> expected{1,  2,  4,  5,  6,  7,  9,  10, 11, 12, 13, 14, 15, 16, 17, 18, 20, 22, 23, 24, 25, 26,
                                  27, 28, 38, 39, 41, 42, 43, 44, 45, 46, 51, 52, 53, 54, 55, 56, 57, 58, 61, 62, 63, 64};
  std::vector<int> codes;
  for (const AuInfo& a : auCatalog()) codes.push_back(a.code);
  EXPECT_EQ(codes, expected);
  EXPECT_EQ(findAu(12)->name, "Lip Corner Puller");
  EXPECT_EQ(findAu(26)->name, "Jaw Drop");
  EXPECT_EQ(findAu(45)->name, "Blink");
  EXPECT_EQ(findAu(3), nullptr);
  EXPECT_EQ(findAu(0), nullptr);
}

TEST(AuCatalog, ChannelsHaveUniqueNamesAndIds) {
  std::set<std::string> names;
  for (std::size_t i = 0; i < channelCount(); ++i) {
    EXPECT_EQ(channels()[i].id, i);
    EXPECT_TRUE(names.insert(channels()[i].name).second) << channels()[i].name;
  }
  EXPECT_TRUE(names.count("AU12L"));
  EXPECT_TRUE(names.count("AU12R"));
  EXPECT_FALSE(names.count("AU12"));
  EXPECT_TRUE(names.count("AU26"));
  EXPECT_FALSE(names.count("AU26L"));
}

TEST(AuCatalog, PlainLateralKeySetsBothSides) {
  auto both = resolveAuKey("AU12");
  ASSERT_TRUE(both);
  ASSERT_EQ(both->size(), 2u);
  EXPECT_EQ(channel((*both)[0]).name, "AU12L");
  EXPECT_EQ(channel((*both)[1]).name, "AU12R");
  auto left = resolveAuKey("AU12L");
  ASSERT_TRUE(left);
  ASSERT_EQ(left->size(), 1u);
  EXPECT_EQ(channel(left->front()).side, Side::Left);
  auto mid = resolveAuKey("AU26");
  ASSERT_TRUE(mid);
  EXPECT_EQ(mid->size(), 1u);
}

TEST(AuCatalog, KeySpellings) {
  EXPECT_TRUE(resolveAuKey("au6"));
  EXPECT_TRUE(resolveAuKey("AU06"));
  EXPECT_TRUE(resolveAuKey("AU6r"));
  EXPECT_FALSE(resolveAuKey("AU26L"));  // midline AU has no side
  EXPECT_FALSE(resolveAuKey("AU3"));
  EXPECT_FALSE(resolveAuKey("AU"));
  EXPECT_FALSE(resolveAuKey("AU12X"));
  EXPECT_FALSE(resolveAuKey("AU-1"));
  EXPECT_FALSE(resolveAuKey("AU 1"));
  EXPECT_FALSE(resolveAuKey("AU0012"));
  EXPECT_FALSE(resolveAuKey("Speed"));
  EXPECT_FALSE(resolveAuKey(""));
  EXPECT_EQ(channelByName("AU12"), std::nullopt);  // two channels, not one
  EXPECT_TRUE(channelByName("AU12L"));
}

TEST(Intensity, NumbersAndLetters) {
  using nlohmann::json;
  EXPECT_EQ(std::get<double>(parseIntensity(json(3))), 3.0);
  EXPECT_EQ(std::get<double>(parseIntensity(json(2.5))), 2.5);
  EXPECT_EQ(std::get<double>(parseIntensity(json("A"))), 1.0);
  EXPECT_EQ(std::get<double>(parseIntensity(json("E"))), 5.0);
  EXPECT_EQ(std::get<double>(parseIntensity(json("c"))), 3.0);
  EXPECT_TRUE(std::holds_alternative<std::string>(parseIntensity(json("F"))));
  EXPECT_TRUE(std::holds_alternative<std::string>(parseIntensity(json("AB"))));
  EXPECT_TRUE(std::holds_alternative<std::string>(parseIntensity(json(5.01))));
  EXPECT_TRUE(std::holds_alternative<std::string>(parseIntensity(json(-0.1))));
  EXPECT_TRUE(std::holds_alternative<std::string>(parseIntensity(json(true))));
  EXPECT_TRUE(std::holds_alternative<std::string>(parseIntensity(json(nullptr))));
  EXPECT_TRUE(std::holds_alternative<std::string>(parseIntensity(json::array())));
  EXPECT_EQ(intensityLetter(0), "");
  EXPECT_EQ(intensityLetter(1), "A");
  EXPECT_EQ(intensityLetter(4.6), "E");
}
