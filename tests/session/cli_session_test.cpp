// `facsrig play`, `facsrig heatmap` and `facsrig --record` as a user runs them.
#include <arpa/inet.h>
#include <gtest/gtest.h>

#include "support/run_command.hpp"
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "session/frame_sink.hpp"
#include "image/image.hpp"
#include "net/udp_client.hpp"
#include "session/text_table.hpp"
#include "session/timeline.hpp"

namespace fs = std::filesystem;

namespace {

using facsrig::test::Result;

Result run(const std::string& args) {
  // Mesa's llvmpipe leaks at exit (not ours): leak checks off for the render command under ASan.
  return facsrig::test::runFacsrig(args, args.rfind("render ", 0) == 0 ? "ASAN_OPTIONS=detect_leaks=0 " : "");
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
  auto t = facsrig::session::readTimelineFile(rec, &warnings);
  ASSERT_TRUE(std::holds_alternative<facsrig::session::Timeline>(t)) << std::get<std::string>(t);
  const auto& rows = std::get<facsrig::session::Timeline>(t).rows;
  ASSERT_GE(rows.size(), 3u);
  EXPECT_EQ(rows[0].time, 0.0);
  EXPECT_EQ(rows[0].values.size(), 2u);  // AU12L, AU12R
  EXPECT_EQ(rows[0].speed, 0.2);
  EXPECT_EQ(facsrig::session::tickOf(rows[1].time, 60), 12u);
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
  auto img = facsrig::image::readPng(png, &error);
  ASSERT_TRUE(img) << error;
  EXPECT_GT(img->width, 1300);  // two panels
  const std::string text = facsrig::session::readTextFile(values, &error).value();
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
  const std::string text = facsrig::session::readTextFile(rec, &error).value();
  EXPECT_EQ(text.rfind("# facsrig recording v1, tick-hz 60", 0), 0u) << text;
  r = run("--listen 127.0.0.1:0 --duration 0.1 --record " + rec);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("it is never overwritten"), std::string::npos) << r.output;
  fs::remove(rec);
}

// kill -9 during a live recording: every change acknowledged before the kill
// (and a tick later, when it is flushed) is in the file, which reads back clean.
TEST(RecordOption, SurvivesKillDashNine) {
  const std::string rec = temp("killed_live.csv");
  // A free port: bind, read it back, release (facsrig binds it a moment later).
  int probe = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::bind(probe, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
  socklen_t len = sizeof addr;
  ::getsockname(probe, reinterpret_cast<sockaddr*>(&addr), &len);
  const int port = ntohs(addr.sin_port);
  ::close(probe);

  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string listen = "127.0.0.1:" + std::to_string(port);
    ::execl(FACSRIG_BINARY, FACSRIG_BINARY, "--listen", listen.c_str(), "--no-idle", "--no-devices", "--log-level", "error", "--record",
            rec.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  facsrig::test::UdpClient client{std::uint16_t(port)};
  std::optional<std::string> reply;
  for (int i = 0; i < 40 && !reply; ++i) reply = client.request(R"({"cmd":"help"})", 250);  // wait until it serves
  ASSERT_TRUE(reply) << "facsrig did not answer on port " << port;
  std::uint64_t lastTick = 0;
  for (int i = 1; i <= 8; ++i) {
    auto r = client.requestWithId(R"({"cmd":"set","aus":{"AU12":)" + std::to_string(i % 5) + R"(},"speed":0.)" +
                                      std::to_string(i) + R"(,"merge":true})", i);
    ASSERT_TRUE(r);
    lastTick = nlohmann::json::parse(*r)["tick"].get<std::uint64_t>();
  }
  // The recorder flushes in the hook before the next tick: wait for two more ticks.
  for (int i = 0; i < 400; ++i) {
    auto r = client.requestWithId(R"({"cmd":"get"})", 1000 + i);
    ASSERT_TRUE(r);
    if (nlohmann::json::parse(*r)["tick"].get<std::uint64_t>() >= lastTick + 2) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));  // 400 polls must span two ticks
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status));

  std::vector<std::string> warnings;
  auto t = facsrig::session::readTimelineFile(rec, &warnings);
  ASSERT_TRUE(std::holds_alternative<facsrig::session::Timeline>(t)) << std::get<std::string>(t);
  const auto& rows = std::get<facsrig::session::Timeline>(t).rows;
  ASSERT_EQ(rows.size(), 8u) << [&] {  // every acknowledged change; no end row (killed)
    std::ifstream in(rec);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].speed, (i + 1) / 10.0);
    ASSERT_EQ(rows[i].values.size(), 2u);
    EXPECT_EQ(rows[i].values[0].value, double((i + 1) % 5));
  }
  EXPECT_TRUE(warnings.empty());
  fs::remove(rec);
}

// Offline rendering on real OSMesa: a 2-second timeline at 30 fps is 60 frames.
TEST(RenderCommand, ATwoSecondTimelineAtThirtyFpsWritesSixtyFrames) {
  const std::string timeline = temp("render.csv"), dir = temp("render_frames");
  fs::remove_all(dir);
  // Neutral for 1 s, then the jaw drops at once (speed 1), held to 2 s.
  std::ofstream(timeline) << "time,AU26,speed\n0,0,1\n1.0,5,1\n2.0,,\n";
  Result r = run("render --timeline " + timeline + " --fps 30 --out " + dir +
                 " --size 96x96 --no-idle --seed 1 --aa none");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("60/60 frames"), std::string::npos) << r.output;  // the progress summary
  std::size_t pngs = 0;
  for (const auto& e : fs::directory_iterator(dir)) pngs += e.path().extension() == ".png";
  EXPECT_EQ(pngs, 60u);
  EXPECT_TRUE(fs::exists(fs::path(dir) / "frame_000059.png"));
  EXPECT_FALSE(fs::exists(fs::path(dir) / "frame_000060.png"));
  std::string error;
  auto frame = [&](int k) { return facsrig::image::readPng((fs::path(dir) / facsrig::session::pngFrameName(k, 60)).string(), &error).value(); };
  // Frame k is time k/30: the row at 1 s shows from frame 31 (one tick after it applies).
  EXPECT_EQ(frame(0).rgba, frame(30).rgba);
  EXPECT_NE(frame(30).rgba, frame(31).rgba);
  EXPECT_EQ(frame(31).rgba, frame(59).rgba);
  // Frames are never overwritten.
  r = run("render --timeline " + timeline + " --fps 30 --out " + dir + " --size 96x96");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("frames are never overwritten"), std::string::npos) << r.output;
  fs::remove_all(dir);
  fs::remove(timeline);
}

TEST(RenderCommand, TimelineErrorsAndVideoWithoutFfmpeg) {
  const std::string timeline = temp("render_bad.csv");
  std::ofstream(timeline) << "time,AU26\n0,x\n";
  Result r = run("render --timeline " + timeline + " --out " + temp("unused") + " --size 64x64");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find(timeline + ":2:3: field AU26: intensity must be a number"), std::string::npos) << r.output;
  std::ofstream(timeline, std::ios::trunc) << "time,AU26\n0,1\n0.1,\n";
  r = run("render --timeline " + timeline + " --video " + temp("x.mp4") + " --size 64x64");
  if (facsrig::session::ffmpegAvailable()) {
    EXPECT_EQ(r.status, 0) << r.output;
  } else {
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.output.find("--video needs ffmpeg"), std::string::npos) << r.output;
  }
  fs::remove(timeline);
}
