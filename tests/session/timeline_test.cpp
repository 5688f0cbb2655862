// The timeline format: what parses, and precise errors for what does not.
#include "session/timeline.hpp"

#include <gtest/gtest.h>

#include <fstream>

using namespace facsrig;
using namespace facsrig::core;
using namespace facsrig::session;

namespace {

Timeline parseOk(const std::string& text, std::vector<std::string>* warnings = nullptr) {
  auto r = parseTimelineCsv(text, "t.csv", warnings);
  if (auto* e = std::get_if<std::string>(&r)) ADD_FAILURE() << *e;
  return std::get_if<Timeline>(&r) ? std::get<Timeline>(r) : Timeline{};
}

std::string parseError(const std::string& text) {
  auto r = parseTimelineCsv(text, "t.csv", nullptr);
  EXPECT_TRUE(std::holds_alternative<std::string>(r)) << "parsed: " << text;
  return std::holds_alternative<std::string>(r) ? std::get<std::string>(r) : "";
}

std::string jsonError(const std::string& text) {
  auto r = parseTimelineJson(text, "t.json");
  EXPECT_TRUE(std::holds_alternative<std::string>(r)) << "parsed: " << text;
  return std::holds_alternative<std::string>(r) ? std::get<std::string>(r) : "";
}

double valueOf(const TimelineRow& row, const char* name) {
  const ChannelId c = *channelByName(name);
  for (const AuValue& v : row.values)
    if (v.channel == c) return v.value;
  return -1.0;  // not set by the row
}

}  // namespace

TEST(TimelineCsv, ParsesCommentsSpacesLettersSidesAndOptionalColumns) {
  const Timeline t = parseOk(
      "# a comment\n"
      "\n"
      " time , AU12 ,AU6L, AU26, speed\r\n"
      "0.0, 3, B, , 0.05\r\n"
      "  # comments anywhere\n"
      "1.25, , , E,\n"
      "2, 0, 0, 0, 1\n");
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(t.rows[0].time, 0.0);
  EXPECT_EQ(valueOf(t.rows[0], "AU12L"), 3.0);
  EXPECT_EQ(valueOf(t.rows[0], "AU12R"), 3.0);
  EXPECT_EQ(valueOf(t.rows[0], "AU6L"), 2.0);
  EXPECT_EQ(valueOf(t.rows[0], "AU6R"), -1.0);   // not a column
  EXPECT_EQ(valueOf(t.rows[0], "AU26"), -1.0);   // blank: unchanged
  EXPECT_EQ(t.rows[0].speed, 0.05);
  EXPECT_EQ(t.rows[1].line, 6u);
  EXPECT_EQ(valueOf(t.rows[1], "AU26"), 5.0);
  EXPECT_FALSE(t.rows[1].speed);
  EXPECT_EQ(t.duration(), 2.0);
  EXPECT_TRUE(t.rows[0].request(9).merge);
  EXPECT_EQ(t.rows[0].request(9).source, 9u);
}

TEST(TimelineCsv, EnvelopeColumns) {
  const Timeline t = parseOk("time,AU1,onset,apex,offset,easing\n0,4,0.3,,0.5,ease-out\n1,2,0.1,0.2,0.1,\n");
  ASSERT_TRUE(t.rows[0].envelope);
  EXPECT_EQ(t.rows[0].envelope->onset, 0.3);
  EXPECT_LT(t.rows[0].envelope->apex, 0.0);  // blank apex: hold
  EXPECT_EQ(t.rows[0].envelope->easing, Easing::EaseOut);
  EXPECT_EQ(t.rows[1].envelope->apex, 0.2);
  EXPECT_EQ(t.rows[1].envelope->easing, Easing::Linear);
}

TEST(TimelineCsv, ErrorsNameFileLineColumnAndField) {
  EXPECT_EQ(parseError("time,AU12,speed\n0,3,0.1\n0.5,  x3,0.1\n"),
            "t.csv:3:7: field AU12: intensity must be a number 0-5 or a letter A-E, got \"x3\"")
      << "(the core's intensity message)";
  EXPECT_EQ(parseError("time,AU12,speed\n0,3,1.5\n"), "t.csv:2:5: field speed: speed must be in [0, 1], got \"1.5\"");
  EXPECT_EQ(parseError("time,AU12\n0,3\n1,3,4\n"), "t.csv:3: 3 fields, but the header (line 1) has 2");
  EXPECT_EQ(parseError("time,AU12,AU99\n"), "t.csv:1:11: unknown column \"AU99\" (expected time, speed, onset, apex, "
                                            "offset, easing, source, say, voice, rate or an AU such as AU12, AU12L)");
  EXPECT_EQ(parseError("AU12\n3\n"), "t.csv:1: the header has no \"time\" column");
  EXPECT_EQ(parseError("time,AU12,AU12L\n"), "t.csv:1:11: column \"AU12L\" sets AU12L, which another column already sets");
  EXPECT_EQ(parseError("time,AU1\n1,2\n0.5,2\n"), "t.csv:3: time goes backwards (0.5 s after 1.000000 s on line 2)");
  EXPECT_EQ(parseError("time,AU1\n,2\n"), "t.csv:2:1: field time: time is missing");
  EXPECT_EQ(parseError("time,AU1\n-1,2\n"), "t.csv:2:1: field time: time must be 0 to 604800 seconds, got \"-1\"");
  EXPECT_EQ(parseError("time,AU1,speed,onset\n0,2,0.1,0.3\n"),
            "t.csv:2: a row with onset/apex/offset/easing (a timed envelope) has no speed");
  EXPECT_EQ(parseError("time,AU1,easing\n0,2,bounce\n"),
            "t.csv:2:5: field easing: unknown easing \"bounce\" (linear, ease-in, ease-out, ease-in-out)");
  EXPECT_EQ(parseError("# only comments\n"), "t.csv: no header line (expected e.g. \"time,AU12,speed\")");
}

TEST(TimelineCsv, ACutLastLineIsSkippedWithAWarning) {
  std::vector<std::string> warnings;
  // Not a recording: an unterminated last line with every field is a normal last row...
  Timeline t = parseOk("time,AU1,AU2\n0,1,1\n1,2,2", &warnings);
  EXPECT_EQ(t.rows.size(), 2u);
  EXPECT_TRUE(warnings.empty());
  // ...one with missing fields was cut short.
  t = parseOk("time,AU1,AU2\n0,1,1\n1,2", &warnings);
  EXPECT_EQ(t.rows.size(), 1u);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0], "t.csv:3: damaged last line (cut short, 2 of 3 fields); skipped");
  // In a recording any unterminated last line is cut, even when its fields are all there ("2" of "2.5").
  warnings.clear();
  t = parseOk(std::string(kRecordingMarker) + " v1\ntime,AU1,AU2\n0,1,1\n1,2,2", &warnings);
  EXPECT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(warnings.size(), 1u);
  // A short line in the middle is an error, not damage.
  EXPECT_EQ(parseError("time,AU1,AU2\n0,1\n1,2,2\n"), "t.csv:2: 2 fields, but the header (line 1) has 3");
}

TEST(TimelineJson, ParsesRowsAndNamesJsonPathsInErrors) {
  auto r = parseTimelineJson(
      R"({"description": "x", "rows": [{"time": 0, "aus": {"AU12": 3}, "speed": 0.2},
          {"time": 1.5, "aus": {"AU1L": "C"}, "onset": 0.2, "easing": "smooth"}, {"time": 3}]})",
      "t.json");
  ASSERT_TRUE(std::holds_alternative<Timeline>(r)) << std::get<std::string>(r);
  const Timeline& t = std::get<Timeline>(r);
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(valueOf(t.rows[0], "AU12R"), 3.0);
  EXPECT_EQ(t.rows[0].speed, 0.2);
  EXPECT_EQ(valueOf(t.rows[1], "AU1L"), 3.0);
  EXPECT_EQ(t.rows[1].envelope->easing, Easing::EaseInOut);
  EXPECT_EQ(t.duration(), 3.0);

  EXPECT_EQ(jsonError(R"({"rows": [{"time": 0, "aus": {"AU99": 1}}]})"), "t.json: /rows/0/aus/AU99: unknown AU \"AU99\"");
  EXPECT_EQ(jsonError(R"({"rows": [{"time": 0}, {"aus": {}}]})"), "t.json: /rows/1/time: missing or not seconds in [0, 604800]");
  EXPECT_EQ(jsonError(R"({"rows": [{"time": 0, "speeed": 1}]})"),
            "t.json: /rows/0/speeed: unknown key (expected time, aus, speed, onset, apex, offset, easing, source, say, voice, rate)");
  EXPECT_EQ(jsonError(R"({"rows": [{"time": 0, "aus": {"AU1": 1}, "speed": 0.1, "onset": 1}]})"),
            "t.json: /rows/0/speed: a timed envelope (onset/apex/offset/easing) has no speed");
  EXPECT_EQ(jsonError("{\"rows\": [\n  {\"time\": 0,}\n]}"), "t.json: line 2, column 14 (byte 25): syntax error while parsing object key - unexpected '}'; expected string literal");
  EXPECT_EQ(jsonError(R"({"rowz": []})"), "t.json: /rowz: unknown key (expected rows, description, format)");
}

TEST(Timeline, ReadsFilesByContentAndChecksAgainstTheFace) {
  const std::string path = testing::TempDir() + "/timeline_read.json";
  std::ofstream(path) << R"(  {"rows": [{"time": 0, "aus": {"AU12": 3}}]})";
  auto r = readTimelineFile(path, nullptr);
  ASSERT_TRUE(std::holds_alternative<Timeline>(r));
  AuController face;
  std::vector<bool> supported(channelCount(), true);
  supported[*channelByName("AU12R")] = false;
  face.setSupported(supported);
  EXPECT_EQ(checkTimeline(std::get<Timeline>(r), face), path + ": /rows/0: AU12R is not supported by this face");
  Timeline t = std::get<Timeline>(r);
  EXPECT_EQ(dropUnsupported(t, face), std::vector<std::string>{"AU12R"});
  EXPECT_EQ(checkTimeline(t, face), "");
  auto missing = readTimelineFile("/nonexistent/x.csv", nullptr);
  EXPECT_EQ(std::get<std::string>(missing), "/nonexistent/x.csv: cannot open file: No such file or directory");
}

TEST(Timeline, TickRule) {
  EXPECT_EQ(tickOf(0.0, 60), 0u);
  EXPECT_EQ(tickOf(1.5, 60), 90u);
  EXPECT_EQ(tickOf(0.033, 60), 2u);    // 1.98 rounds to 2
  EXPECT_EQ(tickOf(0.1, 90), 9u);
  EXPECT_EQ(tickOf(1.0 / 60.0, 60), 1u);
  EXPECT_EQ(tickOf(0.0083, 60), 0u);   // 0.498 rounds down
}
