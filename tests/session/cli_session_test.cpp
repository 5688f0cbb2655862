// `facsrig play`, `facsrig heatmap` and `facsrig --record` as a user runs them.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "image.hpp"
#include "text_table.hpp"
#include "timeline.hpp"

namespace fs = std::filesystem;

namespace {

struct Result {
  int status;
  std::string output;
};

Result run(const std::string& args) {
  const std::string cmd = std::string(FACSRIG_BINARY) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (std::size_t n = fread(buf.data(), 1, buf.size(), p)) out.append(buf.data(), n);
  const int st = pclose(p);
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, out};
}

std::string temp(const std::string& name) {
  const std::string p = testing::TempDir() + "/cli_" + std::to_string(::getpid()) + "_" + name;
  fs::remove(p);
  return p;
}

const std::string kExamples = std::string(FACSRIG_SOURCE_DIR) + "/examples";
const std::string kData = std::string(FACSRIG_SESSION_DATA) + "";

}  // namespace

TEST(PlayCommand, PlaysATimelineToItsEndAndRecordsIt) {
  const std::string timeline = temp("short.csv"), rec = temp("rec.csv");
  std::ofstream(timeline) << "time,AU12,AU1,speed\n0,3,,0.2\n0.2,,4,1\n0.5,,,\n";
  Result r = run("play " + timeline + " --listen 127.0.0.1:0 --seed 4 --no-idle --record " + rec);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("play: finished"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("3 of 3 rows applied"), std::string::npos) << r.output;
  // The recording of the playback is itself a timeline with the same rows.
  std::vector<std::string> warnings;
  auto t = facsrig::readTimelineFile(rec, &warnings);
  ASSERT_TRUE(std::holds_alternative<facsrig::Timeline>(t)) << std::get<std::string>(t);
  const auto& rows = std::get<facsrig::Timeline>(t).rows;
  ASSERT_GE(rows.size(), 3u);
  EXPECT_EQ(rows[0].time, 0.0);
  EXPECT_EQ(rows[0].values.size(), 2u);  // AU12L, AU12R
  EXPECT_EQ(rows[0].speed, 0.2);
  EXPECT_EQ(facsrig::tickOf(rows[1].time, 60), 12u);
  EXPECT_TRUE(warnings.empty());
  fs::remove(timeline);
  fs::remove(rec);
}

TEST(PlayCommand, BadInputsGivePreciseErrors) {
  const std::string timeline = temp("bad.csv");
  std::ofstream(timeline) << "time,AU12\n0,3\n0.5,9\n";
  Result r = run("play " + timeline + " --listen 127.0.0.1:0");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find(timeline + ":3:5: field AU12: intensity out of range 0-5: 9.0"), std::string::npos) << r.output;
  r = run("play " + kData + "/openface_messy.csv --listen 127.0.0.1:0");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("use facsrig play --openface"), std::string::npos) << r.output;
  r = run("play --listen 127.0.0.1:0");
  EXPECT_EQ(r.status, 2);
  fs::remove(timeline);
}

TEST(PlayCommand, PlaysAnOpenFaceCsv) {
  Result r = run("play --openface " + kData + "/openface_messy.csv --confidence 0.8 --listen 127.0.0.1:0 --no-idle");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("6 frames, 3 used, 2 with success 0 and 1 below confidence 0.80"), std::string::npos) << r.output;
}

TEST(HeatmapCommand, DrawsTheExamples) {
  for (const char* e : {"surprise_then_smile.csv", "emfacs_envelopes.json"}) {
    const std::string rec = temp(std::string("example_") + e + ".csv");
    Result r = run("heatmap " + kExamples + "/" + e + " --out " + rec + ".png");
    EXPECT_EQ(r.status, 0) << e << ": " << r.output;
    EXPECT_TRUE(fs::exists(rec + ".png"));
    fs::remove(rec + ".png");
  }
}

TEST(HeatmapCommand, TwoInputsPrintTheirCorrelation) {
  const std::string a = temp("a.csv"), b = temp("b.csv"), png = temp("map.png"), values = temp("values.csv");
  std::ofstream(a) << "time,AU12,AU1,speed\n0,2,0,1\n1,4,1,1\n3,,,\n";
  std::ofstream(b) << "time,AU12,AU1,speed\n0,4,2,1\n1,1,3,1\n3,,,\n";
  Result r = run("heatmap " + a + " " + a + " --out " + png);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("2-D correlation r = 1.0000"), std::string::npos) << r.output;
  fs::remove(png);
  r = run("heatmap " + a + " " + b + " --out " + png + " --rate 1 --aus 1,12 --values " + values);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("2-D correlation r = 0.2548 (Pearson over 2 AUs x 3 columns)"), std::string::npos) << r.output;
  std::string error;
  auto img = facsrig::readPng(png, &error);
  ASSERT_TRUE(img) << error;
  EXPECT_GT(img->width, 1300);  // two panels
  const std::string text = facsrig::readTextFile(values, &error).value();
  EXPECT_NE(text.find(a + ",AU12,2,2.000000,4.0000"), std::string::npos) << text;
  r = run("heatmap " + a + " --out " + png + " --aus 1,99");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--aus: unknown AU \"99\""), std::string::npos) << r.output;
  for (const auto& f : {a, b, png, values}) fs::remove(f);
}

TEST(RecordOption, TheLiveRigRecordsAndRefusesToOverwrite) {
  const std::string rec = temp("live.csv");
  Result r = run("--listen 127.0.0.1:0 --duration 0.3 --record " + rec);
  EXPECT_EQ(r.status, 0) << r.output;
  std::string error;
  const std::string text = facsrig::readTextFile(rec, &error).value();
  EXPECT_EQ(text.rfind("# facsrig recording v1, tick-hz 60", 0), 0u) << text;
  r = run("--listen 127.0.0.1:0 --duration 0.1 --record " + rec);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("it is never overwritten"), std::string::npos) << r.output;
  fs::remove(rec);
}
