// Frame sinks (numbered PNGs) and the progress bar.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "session/frame_sink.hpp"
#include "session/progress_bar.hpp"
#include "session/timeline_render.hpp"

using namespace facsrig;
using namespace facsrig::core;
using namespace facsrig::session;
using namespace facsrig::image;
namespace fs = std::filesystem;

TEST(FrameSink, PngDirectoryWritesNumberedFramesAndNeverOverwrites) {
  const fs::path dir = fs::path(testing::TempDir()) / ("frames_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  std::string error;
  auto sink = makePngDirectorySink(dir.string(), 3, &error);
  ASSERT_TRUE(sink) << error;
  for (int k = 0; k < 3; ++k) {
    Image img{4, 2, std::vector<std::uint8_t>(32, std::uint8_t(k * 50))};
    ASSERT_TRUE(sink->write(img, &error)) << error;
  }
  ASSERT_TRUE(sink->finish(&error));
  for (const char* name : {"frame_000000.png", "frame_000001.png", "frame_000002.png"})
    EXPECT_TRUE(fs::exists(dir / name)) << name;
  auto back = readPng((dir / "frame_000002.png").string(), &error);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->rgba[0], 100);
  EXPECT_FALSE(makePngDirectorySink(dir.string(), 3, &error));
  EXPECT_NE(error.find("frames are never overwritten"), std::string::npos) << error;
  EXPECT_EQ(pngFrameName(12, 2000000), "frame_0000012.png");
  fs::remove_all(dir);
}

TEST(FrameSink, FfmpegMissingIsAClearError) {
  if (ffmpegAvailable()) GTEST_SKIP() << "ffmpeg is installed here";
  std::string error;
  EXPECT_FALSE(makeFfmpegSink("/tmp/x.mp4", 64, 64, 30.0, &error));
  EXPECT_NE(error.find("--video needs ffmpeg"), std::string::npos) << error;
}

TEST(ProgressBar, ShowsFractionCountRateAndEta) {
  std::ostringstream out;
  ProgressBar bar(out, 60, "frames", false);
  EXPECT_EQ(bar.line(30, 2.0), "[###############...............]  50% 30/60 frames  15.0 frames/s  ETA 2 s");
  EXPECT_EQ(bar.line(60, 4.0), "[##############################] 100% 60/60 frames  15.0 frames/s  4.0 s");
  bar.update(10);
  EXPECT_EQ(out.str(), "");  // not a terminal: only the summary
  bar.update(60);
  bar.finish();
  EXPECT_NE(out.str().find("60/60 frames"), std::string::npos);
  std::ostringstream tty;
  ProgressBar live(tty, 4, "frames", true);
  live.update(1);
  EXPECT_EQ(tty.str().substr(0, 1), "\r");
}

// The offline pipeline without a GPU renderer: each frame's image encodes the
// state it was given, so the files prove which state went into which frame.
// (The same pipeline with the OSMesa renderer is `facsrig render --timeline`.)
TEST(TimelineRender, TwoSecondsAtThirtyFpsWriteSixtyNumberedFrames) {
  auto parsed = parseTimelineCsv("time,AU12,speed\n0,0,1\n1.0,5,1\n2.0,,\n", "t.csv", nullptr);
  ASSERT_TRUE(std::holds_alternative<Timeline>(parsed));
  AuController face(ControllerConfig{60, 1, 0.1});
  TimelinePlayer player(std::get<Timeline>(parsed), 60);
  FrameStepper frames(face, player, 30.0);
  const ChannelId au12 = *channelByName("AU12L");
  // The renderer is told each frame's successor: the state it gets next, and none after the last.
  std::vector<std::uint64_t> ticks, nextTicks;
  std::vector<double> nextAu12;
  FrameRenderer paint = [&](const FaceState& s, const FaceState* next, Image& out, std::string*) {
    ticks.push_back(s.tick);
    nextTicks.push_back(next ? next->tick : ~std::uint64_t(0));
    if (!nextAu12.empty()) {
      EXPECT_EQ(nextAu12.back(), s.current[au12]) << "at tick " << s.tick;
    }
    nextAu12.push_back(next ? next->current[au12] : -1.0);
    out = Image{8, 8, std::vector<std::uint8_t>(256, 255)};
    out.rgba[0] = std::uint8_t(s.tick);                       // which tick
    out.rgba[1] = std::uint8_t(std::lround(s.current[au12] * 50));  // what the face showed
    return true;
  };
  const fs::path dir = fs::path(testing::TempDir()) / ("timeline_frames_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  std::string error;
  auto sink = makePngDirectorySink(dir.string(), frames.frames(), &error);
  ASSERT_TRUE(sink) << error;
  std::ostringstream progressOut;
  ProgressBar progress(progressOut, frames.frames(), "frames", false);
  TimelineRenderStats stats;
  ASSERT_TRUE(renderTimeline(frames, paint, *sink, &progress, &stats, &error)) << error;
  EXPECT_EQ(stats.frames, 60u);
  ASSERT_EQ(ticks.size(), 60u);
  for (std::size_t i = 0; i + 1 < ticks.size(); ++i) EXPECT_EQ(nextTicks[i], ticks[i + 1]) << "frame " << i;
  EXPECT_EQ(nextTicks.back(), ~std::uint64_t(0)) << "the last frame has no successor";
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.path().extension() == ".png";
  EXPECT_EQ(files, 60u);
  for (std::uint64_t k : {0u, 29u, 30u, 31u, 59u}) {
    auto img = readPng((dir / pngFrameName(k, 60)).string(), &error);
    ASSERT_TRUE(img) << error;
    EXPECT_EQ(img->rgba[0], 2 * k);
    EXPECT_EQ(img->rgba[1], k >= 31 ? 250 : 0) << k;
  }
  EXPECT_NE(progressOut.str().find("60/60 frames"), std::string::npos);
  fs::remove_all(dir);
}
