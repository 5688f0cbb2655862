// A mono 16-bit PCM WAV file (the voice of `render --say`).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace facsrig::plugins::speech {

bool writeWav(const std::string& path, const std::vector<std::int16_t>& samples, int sampleRate, std::string* error);

}  // namespace facsrig::plugins::speech
