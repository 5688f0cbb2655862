// Frame sinks (numbered PNGs) and the progress bar.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <sstream>

#include "frame_sink.hpp"
#include "progress_bar.hpp"

using namespace facsrig;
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
