// The strict-input toolkit (issue 9): file reading, strict JSON, key and number checks.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/input_file.hpp"
#include "core/strict_json.hpp"
#include "core/timing_json.hpp"

using namespace facsrig;
using namespace facsrig::core;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

struct TempDir {
  fs::path path;
  TempDir() {
    char tmpl[] = "/tmp/facsrig-toolkit-XXXXXX";
    path = mkdtemp(tmpl);
  }
  ~TempDir() { fs::remove_all(path); }
  std::string file(const std::string& name, const std::string& text) const {
    const fs::path p = path / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
};

std::string readError(const std::string& path, std::uint64_t max = 100) {
  std::string error;
  auto text = readInputFile(path, max, "a test file", &error);
  EXPECT_FALSE(text) << path;
  return error;
}

}  // namespace

TEST(InputFile, ReadsARegularFileWhole) {
  TempDir d;
  std::string error;
  auto text = readInputFile(d.file("a.txt", "hello\n"), 100, "a test file", &error);
  ASSERT_TRUE(text) << error;
  EXPECT_EQ(*text, "hello\n");
  auto empty = readInputFile(d.file("e.txt", ""), 100, "a test file", &error);
  ASSERT_TRUE(empty) << error;
  EXPECT_EQ(*empty, "");
}

TEST(InputFile, RefusesWhatIsNotARegularFileWithTheReason) {
  TempDir d;
  EXPECT_EQ(readError(d.path.string()), d.path.string() + ": cannot open file: Is a directory");
  const std::string fifo = (d.path / "fifo").string();
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  // Would block for ever in an ifstream; refused at once.
  EXPECT_EQ(readError(fifo), fifo + ": cannot open file: Is a FIFO (named pipe), not a regular file");
  EXPECT_EQ(readError("/dev/zero"), "/dev/zero: cannot open file: Is a character device, not a regular file");
  EXPECT_EQ(readError((d.path / "missing").string()), (d.path / "missing").string() + ": cannot open file: No such file or directory");
}

TEST(InputFile, RefusesAFileOverItsLimitBeforeReadingIt) {
  TempDir d;
  const std::string big = d.file("big", std::string(101, 'x'));
  EXPECT_EQ(readError(big), big + ": file too large: 101 bytes, the limit for a test file is 100");
  // A sparse file claims its size without the disk: refused without reading 2 GB.
  const std::string sparse = (d.path / "sparse").string();
  ASSERT_EQ(truncate(d.file("sparse", "").c_str(), off_t(2) << 30), 0);
  EXPECT_EQ(readError(sparse, 1000), sparse + ": file too large: 2147483648 bytes, the limit for a test file is 1000");
}

TEST(InputFile, UnreadableFileSaysWhy) {
  if (geteuid() == 0) GTEST_SKIP() << "root reads every file";
  TempDir d;
  const std::string p = d.file("secret", "x");
  chmod(p.c_str(), 0);
  EXPECT_EQ(readError(p), p + ": cannot open file: Permission denied");
}

TEST(StrictJson, RefusesDuplicateKeysWithTheirPath) {
  json j;
  std::string error;
  EXPECT_FALSE(parseJson(R"({"a":{"b":[1,{"c":1,"c":2}]}})", j, &error));
  EXPECT_EQ(error, "/a/b/1/c: duplicate key \"c\"");
  EXPECT_TRUE(parseJson(R"({"a":{"c":1},"b":{"c":2}})", j, &error)) << error;
  // A key on the path with a control character stays one line (found by the profile fuzzer).
  EXPECT_FALSE(parseJson(R"({"ch\nnels":{"AU11R":1,"AU11R":2}})", j, &error));
  EXPECT_EQ(error, "/ch\\nnels/AU11R: duplicate key \"AU11R\"");
}

TEST(StrictJson, RefusesDeepNestingWithItsPlaceBeforeParsing) {
  json j;
  std::string error;
  const std::string deep = "{\"a\":\n" + std::string(100000, '[') + std::string(100000, ']') + "}";
  EXPECT_FALSE(parseJson(deep, j, &error));
  EXPECT_EQ(error, "line 2, column 64 (byte 70): nested deeper than 64 levels");
  EXPECT_EQ(jsonDepthError(R"(["[[[[[", {"x": "{{{{"}])", 2), "");
  EXPECT_EQ(jsonDepthError("[[[", 2), "line 1, column 3 (byte 3): nested deeper than 2 levels");
}

TEST(StrictJson, ChecksKeysNumbersAndTiming) {
  try {
    checkKeys(json{{"a", 1}, {"b\x1b", 2}}, "/x", {"a"});
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_STREQ(e.what(), "/x/b\\e: unknown key (expected a)");
  }
  EXPECT_EQ(boundedNumber(json(-0.0), "/n", 0, 1, "in [0, 1]"), 0.0);
  EXPECT_FALSE(std::signbit(boundedNumber(json(-0.0), "/n", 0, 1, "in [0, 1]")));
  EXPECT_THROW(boundedNumber(json(true), "/n", 0, 1, "in [0, 1]"), ParseError);
  EXPECT_THROW(boundedNumber(json(2), "/n", 0, 1, "in [0, 1]"), ParseError);
  EXPECT_FALSE(parseTiming(json{{"speed", 1}}, ""));
  auto t = parseTiming(json{{"easing", "ease-in"}}, "");
  ASSERT_TRUE(t);
  EXPECT_EQ(t->easing, Easing::EaseIn);
  try {
    parseTiming(json{{"onset", 4000}}, "/rows/3");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_STREQ(e.what(), "/rows/3/onset: must be seconds in [0, 3600]");
  }
}

TEST(Printable, EscapesControlCharactersOnly) {
  EXPECT_EQ(printable("plain é text"), "plain é text");
  EXPECT_EQ(printable(std::string("a\0b\x1b[2J\n\x7f", 9)), "a\\x00b\\e[2J\\n\\x7f");
  EXPECT_EQ(printable(printable("\n")), "\\n");
  EXPECT_EQ(printable("abcdef", 3), "abc...");
}
