// Speech: the face speaks. An API command {"cmd":"say","text":...} turns
// text into espeak-ng audio and phonemes, the phonemes into coarticulated
// visemes, and plays both: the voice through SDL audio, the mouth as the
// source "speech" borrowing the lower-face channels (docs/speech.md).
#pragma once

#include "runtime/plugin.hpp"

namespace facsrig::plugins::speech {
std::unique_ptr<runtime::Plugin> makeSpeechPlugin();
}
