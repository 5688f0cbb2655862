// `facsrig bench` through the real binary: the three kinds of frames it
// times, and the comparison tool that reads its lines.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <fstream>
#include <regex>

#include "support/run_command.hpp"
#include "test_glb.hpp"

using facsrig::test::Result;
using facsrig::test::runFacsrig;

namespace {

const std::string kSrc = FACSRIG_SOURCE_DIR;
const std::string kArgs = "--size 96x96 --aa none --frames 12";

bool has(const Result& r, const std::string& s) { return r.output.find(s) != std::string::npos; }

}  // namespace

TEST(Bench, TimesStaticHeldAndMorphingFrames) {
  const Result r = runFacsrig("bench " + kArgs);
  ASSERT_EQ(r.status, 0) << r.output;
  const std::regex line(
      "96x96\\s+aa none\\s+static\\s+([\\d.]+) fps \\(cpu\\s+[\\d.]+ ms\\)\\s+held\\s+([\\d.]+) fps \\(cpu\\s+[\\d.]+ "
      "ms\\)\\s+morph\\s+([\\d.]+) fps .*frame time [-+][\\d.]+ % over static, [-+][\\d.]+ % over held\\)");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.output, m, line)) << r.output;
  for (std::size_t i = 1; i <= 3; ++i) EXPECT_GT(std::stod(m[i].str()), 0.0) << r.output;
}

// Held frames show an expression but upload nothing after their first
// frame; morphing ones upload every frame.
TEST(Bench, HeldFramesUploadNothingAndMorphingOnesDo) {
  const Result r = runFacsrig("bench --stages " + kArgs);
  ASSERT_EQ(r.status, 0) << r.output;
  ASSERT_TRUE(has(r, "stage (ms)          static      held     morph")) << r.output;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.output, m, std::regex("vertices uploaded a frame: static 0, held 0, morph (\\d+)\n")))
      << r.output;
  EXPECT_GT(std::stoi(m[1].str()), 1000) << r.output;  // most of the head's 28,911
}

// tools/bench-compare.py reads the bench's lines, held included, also
// against an older bench that has no held frames (a stand-in script).
TEST(Bench, TheComparisonToolReadsEveryKindOfFrame) {
  const std::string old = facsrig::test::tempDir() + "/old-bench.sh";
  std::ofstream(old) << "#!/bin/sh\necho ' 96x96   aa none  static  100.0 fps (cpu  10.0 ms)   morph   90.0 fps (cpu  11.0 "
                        "ms; blend 0.50 ms)'\n";
  ASSERT_EQ(::chmod(old.c_str(), 0755), 0);
  const Result r = facsrig::test::runCommand("python3 " + kSrc + "/tools/bench-compare.py --runs 1 A=" + FACSRIG_BINARY +
                                             " B=" + old + " -- " + kArgs);
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string& out = r.output;
  for (const char* pose : {"static", "morph"})
    EXPECT_TRUE(std::regex_search(
        out, std::regex(std::string("\\| 96x96 \\| none \\| ") + pose + " \\| [\\d.]+ \\([\\d.]+\\) \\| [\\d.]+ \\(")))
        << pose << ":\n" << out;
  EXPECT_TRUE(std::regex_search(out, std::regex("\\| 96x96 \\| none \\| held \\| [\\d.]+ \\([\\d.]+\\) \\| - \\| - \\|")))
      << out;
}
