// `facsrig bench` through the real binary: the three kinds of frames it
// times, and the comparison tool that reads its lines.
#include <gtest/gtest.h>

#include <regex>

#include "support/run_command.hpp"

using facsrig::test::Result;
using facsrig::test::runFacsrig;

namespace {

const std::string kSrc = FACSRIG_SOURCE_DIR;
const std::string kArgs = "--size 96x96 --aa none --frames 12";

bool has(const Result& r, const std::string& s) { return r.output.find(s) != std::string::npos; }

// The value in `column` (0 static, 1 held, 2 morph) of a --stages row.
double stageMs(const std::string& output, const std::string& stage, int column) {
  const std::regex row("\\n\\s+" + stage + "\\s+([\\d.]+)\\s+([\\d.]+)\\s+([\\d.]+)");
  std::smatch m;
  if (!std::regex_search(output, m, row)) return -1.0;
  return std::stod(m[std::size_t(column) + 1].str());
}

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

// Held frames show an expression but blend and upload nothing after their
// first frame; morphing ones upload every frame.
TEST(Bench, HeldFramesUploadNothingAndMorphingOnesDo) {
  const Result r = runFacsrig("bench --stages " + kArgs);
  ASSERT_EQ(r.status, 0) << r.output;
  ASSERT_TRUE(has(r, "stage (ms)          static      held     morph")) << r.output;
  EXPECT_EQ(stageMs(r.output, "upload", 0), 0.0) << r.output;
  EXPECT_EQ(stageMs(r.output, "upload", 1), 0.0) << r.output;
  EXPECT_GT(stageMs(r.output, "upload", 2), 0.0) << r.output;
}

// tools/bench-compare.py reads the bench's lines, held included.
TEST(Bench, TheComparisonToolReadsEveryKindOfFrame) {
  const std::string cmd = "python3 " + kSrc + "/tools/bench-compare.py --runs 1 A=" + FACSRIG_BINARY + " -- " + kArgs + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string out;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  ASSERT_EQ(pclose(p), 0) << out;
  for (const char* pose : {"static", "held", "morph"})
    EXPECT_TRUE(std::regex_search(out, std::regex(std::string("\\| 96x96 \\| none \\| ") + pose + " \\| [\\d.]+ \\(")))
        << pose << ":\n" << out;
}
