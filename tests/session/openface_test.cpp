// OpenFace 2.x CSV replay: messy headers, failed and low-confidence frames.
#include "session/openface.hpp"

#include <gtest/gtest.h>

#include "session/timeline_player.hpp"

using namespace facsrig;
using namespace facsrig::core;
using namespace facsrig::session;

namespace {

const std::string kMessy = std::string(FACSRIG_SESSION_DATA) + "/openface_messy.csv";

double valueOf(const TimelineRow& row, const char* name) {
  const ChannelId c = *channelByName(name);
  for (const AuValue& v : row.values)
    if (v.channel == c) return v.value;
  return -1.0;
}

}  // namespace

TEST(OpenFace, MessyHeadersAndFailedRowsGiveTheExpectedRows) {
  OpenFaceStats stats;
  std::vector<std::string> warnings;
  auto r = readOpenFace(kMessy, OpenFaceOptions{}, &stats, &warnings);
  ASSERT_TRUE(std::holds_alternative<Timeline>(r)) << std::get<std::string>(r);
  const Timeline& t = std::get<Timeline>(r);
  EXPECT_EQ(stats.rows, 6u);
  EXPECT_EQ(stats.used, 3u);
  EXPECT_EQ(stats.failed, 2u);
  EXPECT_EQ(stats.lowConfidence, 1u);
  EXPECT_EQ(stats.aus, (std::vector<std::string>{"AU01_r", "AU04_r", "AU12_r", "AU26_r", "AU28_c"}));
  EXPECT_TRUE(warnings.empty());
  ASSERT_EQ(t.rows.size(), 4u);  // three good frames and the end at the last frame's time
  EXPECT_EQ(t.rows[0].time, 0.0);
  EXPECT_EQ(valueOf(t.rows[0], "AU12L"), 1.5);
  EXPECT_EQ(valueOf(t.rows[0], "AU12R"), 1.5);
  EXPECT_EQ(valueOf(t.rows[0], "AU1L"), 0.2);
  EXPECT_EQ(valueOf(t.rows[0], "AU28"), 0.0);
  EXPECT_EQ(t.rows[1].time, 0.033);
  EXPECT_EQ(valueOf(t.rows[1], "AU28"), 3.0);  // AU28_c presence -> 3
  EXPECT_EQ(valueOf(t.rows[1], "AU26"), 0.5);
  EXPECT_EQ(t.rows[2].time, 0.133);             // frames 3 (success 0) and 4 (confidence 0.55) skipped
  EXPECT_EQ(valueOf(t.rows[2], "AU12L"), 5.0);  // 5.30 clamped to the scale
  EXPECT_EQ(valueOf(t.rows[2], "AU1R"), 0.0);   // -0.10 clamped
  EXPECT_EQ(valueOf(t.rows[2], "AU4L"), 1.25);
  EXPECT_EQ(t.rows[2].speed, 1.0);
  EXPECT_TRUE(t.rows[3].values.empty());
  EXPECT_EQ(t.duration(), 0.167);
}

TEST(OpenFace, DrivesTheFaceAndHoldsTheLastGoodValues) {
  auto r = readOpenFace(kMessy, OpenFaceOptions{}, nullptr, nullptr);
  ASSERT_TRUE(std::holds_alternative<Timeline>(r));
  AuController face(ControllerConfig{60, 1, 0.1});
  TimelinePlayer player(std::get<Timeline>(r), 60);
  const ChannelId au12 = *channelByName("AU12R"), au4 = *channelByName("AU4L"), au28 = *channelByName("AU28");
  std::vector<double> au12v, au4v, au28v;  // currents after each tick
  for (int i = 0; i < 12; ++i) {
    player.step(face);
    face.tick();
    au12v.push_back(face.current(au12));
    au4v.push_back(face.current(au4));
    au28v.push_back(face.current(au28));
  }
  // Frame times 0, 0.033, 0.133 fall on ticks 0, 2 and 8 (round(t * 60)); speed 1 follows exactly.
  EXPECT_EQ(au12v[0], 1.5);   // after tick 1
  EXPECT_EQ(au12v[1], 1.5);
  EXPECT_EQ(au12v[2], 2.0);   // tick 2's row, shown after tick 3
  EXPECT_EQ(au28v[2], 3.0);
  for (int i = 3; i <= 7; ++i) EXPECT_EQ(au12v[std::size_t(i)], 2.0) << "held through the failed and blurry frames";
  EXPECT_EQ(au4v[7], 0.0);    // the blurry frame's 4.9 never shows
  EXPECT_EQ(au12v[8], 5.0);
  EXPECT_EQ(au4v[8], 1.25);
  EXPECT_EQ(au28v[8], 0.0);
  EXPECT_EQ(au12v[11], 5.0);  // the last frames failed: the face holds
  EXPECT_TRUE(player.finished(face.tickCount()));
}

TEST(OpenFace, TheConfidenceThresholdIsAnOption) {
  OpenFaceOptions o;
  o.minConfidence = 0.5;
  OpenFaceStats stats;
  auto r = readOpenFace(kMessy, o, &stats, nullptr);
  ASSERT_TRUE(std::holds_alternative<Timeline>(r));
  EXPECT_EQ(stats.used, 4u);
  EXPECT_EQ(valueOf(std::get<Timeline>(r).rows[2], "AU4R"), 4.9);
}

TEST(OpenFace, ErrorsNameFileLineAndColumn) {
  const std::string bad = std::string(FACSRIG_SESSION_DATA) + "/openface_bad_number.csv";
  auto r = readOpenFace(bad, OpenFaceOptions{}, nullptr, nullptr);
  ASSERT_TRUE(std::holds_alternative<std::string>(r));
  EXPECT_EQ(std::get<std::string>(r), bad + ":3:28: column AU12_r: not a number: \"abc\"");

  auto noTime = parseOpenFace("frame, AU01_r\n1, 2\n", "x.csv", OpenFaceOptions{}, nullptr, nullptr);
  EXPECT_EQ(std::get<std::string>(noTime), "x.csv:1: no \"timestamp\" column: is this an OpenFace 2.x output CSV?");
  auto noAus = parseOpenFace("frame, timestamp\n1, 0\n", "x.csv", OpenFaceOptions{}, nullptr, nullptr);
  EXPECT_EQ(std::get<std::string>(noAus), "x.csv:1: no AU columns (AUxx_r or AUxx_c) in the header");
  auto backwards = parseOpenFace("timestamp, AU01_r\n0.5, 1\n0.2, 1\n", "x.csv", OpenFaceOptions{}, nullptr, nullptr);
  EXPECT_EQ(std::get<std::string>(backwards), "x.csv:3:1: column timestamp: time goes backwards");
  auto fields = parseOpenFace("timestamp, AU01_r\n0.5, 1, 3\n0.6, 1\n", "x.csv", OpenFaceOptions{}, nullptr, nullptr);
  EXPECT_EQ(std::get<std::string>(fields), "x.csv:2: 3 fields, but the header (line 1) has 2");
}

TEST(OpenFace, ACutLastLineIsSkippedAndOtherFacesIgnored) {
  std::vector<std::string> warnings;
  OpenFaceStats stats;
  auto r = parseOpenFace("face_id, timestamp, AU01_r\n0, 0.0, 1\n1, 0.0, 5\n0, 0.1, 2\n0, 0.2", "x.csv", OpenFaceOptions{},
                         &stats, &warnings);
  ASSERT_TRUE(std::holds_alternative<Timeline>(r)) << std::get<std::string>(r);
  EXPECT_EQ(std::get<Timeline>(r).rows.size(), 2u);
  EXPECT_EQ(stats.otherFaces, 1u);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0], "x.csv:5: damaged last line (cut short, 2 of 3 fields); skipped");
  EXPECT_TRUE(looksLikeOpenFace("frame, face_id, timestamp, AU01_r\n"));
  EXPECT_FALSE(looksLikeOpenFace("time,AU1\n"));
}
