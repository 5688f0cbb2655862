// Text to speech with Debian's espeak-ng: the audio samples and the phonemes
// with their start times (espeak-ng's phoneme events, IPA names), in one
// synchronous call. espeak-ng is a process-wide singleton, so calls are
// serialised here; it is initialised on the first call, not at start.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace facsrig::plugins::speech {

inline constexpr std::size_t kMaxSayBytes = 600;  // about 40 s of speech at 160 wpm
inline constexpr std::size_t kMaxVoiceBytes = 40;
inline constexpr int kMinRate = 80, kMaxRate = 450;  // espeak-ng's words per minute
inline constexpr int kDefaultRate = 160;

struct SayRequest {
  std::string text;
  std::string voice = "en-us";
  int rate = kDefaultRate;
};

struct Phoneme {
  std::string ipa;  // "b", "ɑː", "aɪ"; empty for a pause
  double start = 0.0, end = 0.0;  // seconds from the start of the audio
};

struct Utterance {
  int sampleRate = 22050;
  std::vector<std::int16_t> samples;  // mono
  std::vector<Phoneme> phonemes;      // in time order, end = next start
  double duration() const { return sampleRate > 0 ? double(samples.size()) / sampleRate : 0.0; }
};

// The reason a request cannot be spoken (empty text, text over kMaxSayBytes,
// NUL bytes, rate out of range, malformed voice name); empty when it can.
// Does not touch espeak-ng: an unknown voice is found by synthesize().
std::string checkSayRequest(const SayRequest& r);

inline constexpr double kMaxSynthesisSeconds = 5.0;  // wall time; the text limit keeps it near 0.1 s

// Synthesises the whole utterance; nothing on failure, with *error
// ("voice 'xx': not an espeak-ng voice"). `cancelled`, when given, is asked
// as audio arrives (about every 0.1 s of speech): true aborts with *error
// "cancelled". Synthesis over kMaxSynthesisSeconds is aborted too.
std::optional<Utterance> synthesize(const SayRequest& r, std::string* error,
                                    const std::function<bool()>& cancelled = {});

}  // namespace facsrig::plugins::speech
