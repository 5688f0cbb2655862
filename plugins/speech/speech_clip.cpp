#include "plugins/speech/speech_clip.hpp"

#include <algorithm>

namespace facsrig::plugins::speech {

std::size_t SpeechClip::phonemeCount() const {
  return std::size_t(std::count_if(utterance.phonemes.begin(), utterance.phonemes.end(),
                                   [](const Phoneme& p) { return !p.ipa.empty(); }));
}

std::shared_ptr<const SpeechClip> makeClip(const SayRequest& r, const VisemeTable& table, std::string* error,
                                           const std::function<bool()>& cancelled) {
  auto u = synthesize(r, error, cancelled);
  if (!u) return nullptr;
  int unknown = 0;
  auto segments = visemeSegments(u->phonemes, table, &unknown);
  const double duration = u->duration();
  return std::make_shared<const SpeechClip>(
      SpeechClip{std::move(*u), MouthTrack(table, std::move(segments), duration), unknown});
}

}  // namespace facsrig::plugins::speech
