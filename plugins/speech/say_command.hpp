// The "say" API command's request, parsed strictly (types, the text limit,
// the rate range) before anything is synthesised or applied:
//   {"cmd":"say","text":"Hello","voice":"en-us","rate":160}
//   {"cmd":"say","stop":true}
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <variant>

#include "plugins/speech/espeak_synth.hpp"

namespace facsrig::plugins::speech {

struct SayStop {};

// Throws ParseError with the JSON path for a bad request.
std::variant<SayRequest, SayStop> parseSayCommand(const nlohmann::json& m, const std::string& defaultVoice);

}  // namespace facsrig::plugins::speech
