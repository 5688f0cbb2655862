// What the speech render tests read back: 16-bit samples from a WAV or raw
// file, and the output of a tool (ffprobe, ffmpeg) run through the shell.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace facsrig::test {

// `skip` bytes of header first (44 for the WAVs facsrig writes).
inline std::vector<std::int16_t> readSamples(const std::filesystem::path& p, std::size_t skip = 0) {
  std::ifstream in(p, std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), {});
  std::vector<std::int16_t> s((bytes.size() > skip ? bytes.size() - skip : 0) / 2);
  if (!s.empty()) std::memcpy(s.data(), bytes.data() + skip, s.size() * 2);
  return s;
}

inline std::string runTool(const std::string& cmd) {
  std::string out;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return out;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  pclose(p);
  return out;
}

}  // namespace facsrig::test
