#include "plugins/speech/wav_file.hpp"

#include <cstring>
#include <fstream>

namespace facsrig::plugins::speech {
namespace {

void put32(std::ofstream& o, std::uint32_t v) {
  const char b[4] = {char(v), char(v >> 8), char(v >> 16), char(v >> 24)};
  o.write(b, 4);
}
void put16(std::ofstream& o, std::uint16_t v) {
  const char b[2] = {char(v), char(v >> 8)};
  o.write(b, 2);
}

}  // namespace

bool writeWav(const std::string& path, const std::vector<std::int16_t>& samples, int sampleRate, std::string* error) {
  std::ofstream o(path, std::ios::binary | std::ios::trunc);
  if (!o) {
    *error = path + ": cannot create: " + std::strerror(errno);
    return false;
  }
  const std::uint32_t data = std::uint32_t(samples.size() * 2);
  o.write("RIFF", 4);
  put32(o, 36 + data);
  o.write("WAVEfmt ", 8);
  put32(o, 16);
  put16(o, 1);  // PCM
  put16(o, 1);  // mono
  put32(o, std::uint32_t(sampleRate));
  put32(o, std::uint32_t(sampleRate) * 2);
  put16(o, 2);
  put16(o, 16);
  o.write("data", 4);
  put32(o, data);
  for (std::int16_t s : samples) put16(o, std::uint16_t(s));  // little-endian whatever the host
  if (!o.flush()) {
    *error = path + ": write failed";
    return false;
  }
  return true;
}

}  // namespace facsrig::plugins::speech
