#include "plugins/speech/espeak_synth.hpp"

#include <espeak-ng/speak_lib.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstring>
#include <mutex>

namespace facsrig::plugins::speech {
namespace {

std::mutex espeakMutex;  // espeak-ng keeps global state: one synthesis at a time
int espeakRate = 0;      // sample rate once initialised, -1 when it failed

// What one synthesis collects; the callback gets it through espeak's user_data.
struct Collect {
  Utterance* out;
  std::size_t maxSamples;
  const std::function<bool()>* cancelled;
  std::chrono::steady_clock::time_point deadline;
  bool overflow = false, aborted = false, late = false;
};

int onSynth(short* wav, int count, espeak_EVENT* events) {
  auto* c = static_cast<Collect*>(events->user_data);
  if (*c->cancelled && (*c->cancelled)()) {
    c->aborted = true;
    return 1;  // abort synthesis: a newer say or a stop
  }
  if (std::chrono::steady_clock::now() > c->deadline) {
    c->late = true;
    return 1;
  }
  if (wav && count > 0) {
    if (c->out->samples.size() + std::size_t(count) > c->maxSamples) {
      c->overflow = true;
      return 1;  // abort synthesis
    }
    c->out->samples.insert(c->out->samples.end(), wav, wav + count);
  }
  for (espeak_EVENT* e = events; e->type != espeakEVENT_LIST_TERMINATED; ++e) {
    if (e->type != espeakEVENT_PHONEME) continue;
    char name[sizeof e->id.string + 1] = {};
    std::memcpy(name, e->id.string, sizeof e->id.string);
    Phoneme p;
    p.ipa = name;
    p.start = e->audio_position / 1000.0;
    c->out->phonemes.push_back(std::move(p));
  }
  return 0;
}

bool ensureInitialised(std::string* error) {
  if (espeakRate == 0) {
    // DONT_EXIT: a missing data directory is an error here, not exit().
    espeakRate = espeak_Initialize(AUDIO_OUTPUT_SYNCHRONOUS, 100, nullptr,
                                   espeakINITIALIZE_PHONEME_EVENTS | espeakINITIALIZE_PHONEME_IPA |
                                       espeakINITIALIZE_DONT_EXIT);
    if (espeakRate > 0) espeak_SetSynthCallback(onSynth);
    else espeakRate = -1;
  }
  if (espeakRate < 0) *error = "espeak-ng could not start (is espeak-ng-data installed?)";
  return espeakRate > 0;
}

// Each phoneme lasts until the next one starts; the last until the audio ends.
void closePhonemes(Utterance& u) {
  const double end = u.duration();
  for (std::size_t i = 0; i < u.phonemes.size(); ++i) {
    Phoneme& p = u.phonemes[i];
    p.start = std::min(p.start, end);
    p.end = i + 1 < u.phonemes.size() ? std::max(p.start, std::min(u.phonemes[i + 1].start, end)) : end;
  }
}

}  // namespace

std::string checkSayRequest(const SayRequest& r) {
  if (r.text.empty()) return "text is empty";
  if (r.text.size() > kMaxSayBytes)
    return "text is " + std::to_string(r.text.size()) + " bytes, over the limit of " + std::to_string(kMaxSayBytes);
  if (r.text.find('\0') != std::string::npos) return "text contains a NUL byte";
  if (r.text.find_first_not_of(" \t\r\n") == std::string::npos) return "text is only white space";
  if (r.rate < kMinRate || r.rate > kMaxRate)
    return "rate " + std::to_string(r.rate) + " is outside " + std::to_string(kMinRate) + "-" + std::to_string(kMaxRate) +
           " words per minute";
  if (r.voice.empty() || r.voice.size() > kMaxVoiceBytes) return "voice name must be 1-" + std::to_string(kMaxVoiceBytes) + " bytes";
  for (char ch : r.voice)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_' || ch == '+'))
      return "voice name '" + r.voice + "' may contain only letters, digits, - _ +";
  return {};
}

std::optional<Utterance> synthesize(const SayRequest& r, std::string* error, const std::function<bool()>& cancelled) {
  if (std::string why = checkSayRequest(r); !why.empty()) {
    *error = why;
    return std::nullopt;
  }
  std::lock_guard lock(espeakMutex);
  if (!ensureInitialised(error)) return std::nullopt;
  if (espeak_SetVoiceByName(r.voice.c_str()) != EE_OK) {
    *error = "voice '" + r.voice + "': not an espeak-ng voice (espeak-ng --voices lists them)";
    return std::nullopt;
  }
  espeak_SetParameter(espeakRATE, r.rate, 0);
  Utterance u;
  u.sampleRate = espeakRate;
  // Even at the slowest rate a byte of text is far less than a second.
  Collect c{&u, std::size_t(espeakRate) * (10 + r.text.size() / 2), &cancelled,
            std::chrono::steady_clock::now() +
                std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(kMaxSynthesisSeconds))};
  const espeak_ERROR e =
      espeak_Synth(r.text.c_str(), r.text.size() + 1, 0, POS_CHARACTER, 0, espeakCHARS_UTF8, nullptr, &c);
  if (c.aborted) *error = "cancelled";
  else if (c.late) *error = "synthesis took over " + std::to_string(int(kMaxSynthesisSeconds)) + " s; aborted";
  else if (c.overflow) *error = "speech longer than the limit for its text";
  else if (e != EE_OK) *error = "espeak-ng failed to synthesise the text";
  if (c.aborted || c.late || c.overflow || e != EE_OK) return std::nullopt;
  closePhonemes(u);
  return u;
}

}  // namespace facsrig::plugins::speech
