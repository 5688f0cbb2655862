// One utterance ready to show: espeak-ng's audio, its viseme segments and
// the mouth track that coarticulates them. Made whole before anything is
// applied, so a refused request never half-moves the face.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "plugins/speech/coarticulation.hpp"
#include "plugins/speech/espeak_synth.hpp"
#include "plugins/speech/viseme_table.hpp"

namespace facsrig::plugins::speech {

struct SpeechClip {
  Utterance utterance;
  MouthTrack track;
  int unknownPhonemes = 0;
  std::size_t phonemeCount() const;  // spoken phonemes (pauses not counted)
};

// Synthesises `r` and builds its track with `table` (which must outlive the
// clip); nothing with *error on failure.
std::shared_ptr<const SpeechClip> makeClip(const SayRequest& r, const VisemeTable& table, std::string* error,
                                           const std::function<bool()>& cancelled = {});

}  // namespace facsrig::plugins::speech
